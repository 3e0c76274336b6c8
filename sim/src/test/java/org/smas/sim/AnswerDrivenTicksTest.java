package org.smas.sim;

import static org.assertj.core.api.Assertions.assertThat;
import static org.awaitility.Awaitility.await;

import java.time.Duration;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.Test;

class AnswerDrivenTicksTest {
    private static final long NO_TIMEOUT = Duration.ofMinutes(5).toNanos();

    private final AtomicBoolean answered = new AtomicBoolean();
    private final AtomicBoolean running = new AtomicBoolean(true);
    private final MatchCounters counters = new MatchCounters();
    private final List<String> playedOn = new CopyOnWriteArrayList<>();

    private AnswerDrivenTicks ticks(long timeoutNanos) {
        return new AnswerDrivenTicks(answered::get, running::get, timeoutNanos, counters);
    }

    /** A tick: who played it; the answers of its new frame are not in yet; the game stops after {@code last}. */
    private AnswerDrivenTicks.Tick tick(int last) {
        return () -> {
            playedOn.add(Thread.currentThread().getName());
            answered.set(false);
            return playedOn.size() < last;
        };
    }

    @Test
    void theLastAnswersThreadPlaysTheTickAndTheMatchThreadOnlyWaits() throws Exception {
        AnswerDrivenTicks t = ticks(NO_TIMEOUT);
        AtomicInteger announced = new AtomicInteger();
        Thread match = new Thread(() -> t.run(announced::incrementAndGet, tick(3)), "match");
        assertThat(t.answered()).as("before the game runs: the match thread is woken as before").isFalse();
        match.start();
        // the first frame is out and the match thread waits: from now on the answers play
        await().until(() -> announced.get() == 1 && match.getState() == Thread.State.TIMED_WAITING);
        Thread answers = new Thread(() -> {
            for (int i = 0; i < 3; i++) {
                await().until(() -> !answered.get());
                answered.set(true);
                assertThat(t.answered()).isTrue();
            }
        }, "answers");
        answers.start();
        answers.join(10_000);
        match.join(10_000);
        assertThat(match.isAlive()).as("the match thread is back once the game is over").isFalse();
        assertThat(playedOn).containsExactly("answers", "answers", "answers");
        assertThat(counters.lockstepTimeouts()).isZero();
    }

    @Test
    void withAnAnswerMissingTheMatchThreadPlaysAfterTheTimeOutAndCountsIt() {
        AnswerDrivenTicks t = ticks(Duration.ofMillis(20).toNanos());
        t.run(() -> { }, tick(2));
        assertThat(playedOn).containsExactly("main", "main");
        assertThat(counters.lockstepTimeouts()).isEqualTo(2);
    }

    @Test
    void aFailingTickStopsTheAnswersAndIsThrownOnTheMatchThread() throws Exception {
        AnswerDrivenTicks t = ticks(NO_TIMEOUT);
        answered.set(true);
        AnswerDrivenTicks.Tick failing = () -> {
            throw new IllegalStateException("broken tick");
        };
        org.assertj.core.api.Assertions.assertThatThrownBy(() -> t.run(() -> { }, failing))
                .hasMessage("broken tick");
        assertThat(t.answered()).as("answers play nothing once the match thread is back").isFalse();
    }
}
