package org.smas.sim;

import static org.assertj.core.api.Assertions.assertThat;
import static org.awaitility.Awaitility.await;

import java.time.Duration;
import java.util.List;
import java.util.Set;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.Test;
import org.smas.protocol.GameState;
import org.smas.protocol.VisionFrame;
import org.smas.sim.play.Goal;
import org.smas.sim.play.MatchSetup;
import org.smas.sim.play.TeamKind;
import org.smas.sim.net.FramePublisher;
import org.smas.sim.testing.ChaserRoster;

class MatchEngineTest {

    /** Keeps every frame published. */
    static final class CapturingPublisher implements FramePublisher {
        final List<VisionFrame> frames = new CopyOnWriteArrayList<>();

        @Override
        public void publish(VisionFrame frame) {
            frames.add(frame);
        }

        @Override
        public Set<Integer> subscribedRobots() {
            return Set.of();
        }

        VisionFrame last() {
            return frames.get(frames.size() - 1);
        }
    }

    @Test
    void commandsMoveTheGameThroughItsStatesAndTheWorldOnlyMovesWhileRunning() throws Exception {
        MatchSetup setup = MatchSetup.of(4, 5, TeamKind.BASELINE, TeamKind.DMOD);
        EngineSettings settings = new EngineSettings(setup, ClockMode.REALTIME, 250, 100, false, 0, null);
        MatchEngine engine = new MatchEngine(settings, new ChaserRoster(setup));
        CapturingPublisher vision = new CapturingPublisher();
        engine.publishTo(vision);
        List<String> changes = new CopyOnWriteArrayList<>();
        engine.addListener(new MatchListener() {
            @Override
            public void afterTick(WorldSnapshot snapshot) {
            }

            @Override
            public void onStateChange(GameState from, GameState to) {
                changes.add(from + ">" + to);
            }
        });
        engine.launch();
        try {
            // waiting: frames go out with GM 0, the world stays at kick-off
            await().atMost(Duration.ofSeconds(5)).until(() -> vision.frames.size() >= 3);
            assertThat(engine.state()).isEqualTo(GameState.WAITING);
            assertThat(vision.last().state()).isEqualTo(GameState.WAITING);
            assertThat(engine.snapshot().time().tick()).isZero();
            assertThat(engine.resume()).isFalse();

            assertThat(engine.start()).isTrue();
            await().atMost(Duration.ofSeconds(5)).until(() -> engine.snapshot().time().tick() >= 10);
            assertThat(vision.last().state()).isEqualTo(GameState.RUNNING);

            assertThat(engine.pause()).isTrue();
            await().atMost(Duration.ofSeconds(5)).until(() -> vision.last().state() == GameState.PAUSED);
            long pausedAt = engine.snapshot().time().tick();
            int sent = vision.frames.size();
            await().atMost(Duration.ofSeconds(5)).until(() -> vision.frames.size() >= sent + 3);
            assertThat(engine.snapshot().time().tick()).isEqualTo(pausedAt);
            assertThat(vision.last().tick()).isEqualTo(pausedAt);

            assertThat(engine.resume()).isTrue();
            await().atMost(Duration.ofSeconds(5)).until(() -> engine.snapshot().time().tick() > pausedAt + 5);
            assertThat(engine.end()).isTrue();
            assertThat(engine.awaitEnd(Duration.ofSeconds(5))).isTrue();
        } finally {
            engine.close();
        }
        assertThat(engine.state()).isEqualTo(GameState.ENDED);
        assertThat(vision.last().state()).isEqualTo(GameState.ENDED);
        assertThat(changes).containsExactly("WAITING>RUNNING", "RUNNING>PAUSED", "PAUSED>RUNNING", "RUNNING>ENDED");
        // tags increase strictly, ticks never go back
        for (int i = 1; i < vision.frames.size(); i++) {
            assertThat(vision.frames.get(i).tag()).isGreaterThan(vision.frames.get(i - 1).tag());
            assertThat(vision.frames.get(i).tick()).isGreaterThanOrEqualTo(vision.frames.get(i - 1).tick());
        }
    }

    @Test
    void inProcessMatchRunsToItsLimitAndTellsListenersEveryTickAndGoal() {
        MatchSetup setup = MatchSetup.of(9, 3, TeamKind.BASELINE, TeamKind.DMOD);
        EngineSettings settings = EngineSettings.inProcess(setup);
        MatchEngine engine = new MatchEngine(settings, new ChaserRoster(settings.setup()));
        AtomicInteger ticks = new AtomicInteger();
        List<Goal> goals = new CopyOnWriteArrayList<>();
        engine.addListener(new MatchListener() {
            @Override
            public void afterTick(WorldSnapshot s) {
                if (s.time().state() == GameState.RUNNING || s.time().tick() == s.time().totalTicks()) {
                    ticks.incrementAndGet();
                }
            }

            @Override
            public void onGoal(Goal goal, WorldSnapshot s) {
                goals.add(goal);
                assertThat(s.score().west() + s.score().east()).isEqualTo(goals.size());
            }
        });
        engine.run();
        WorldSnapshot s = engine.snapshot();
        assertThat(s.time().state()).isEqualTo(GameState.ENDED);
        assertThat(s.time().tick()).isEqualTo(7200);
        assertThat(s.remainingSeconds()).isZero();
        assertThat(ticks.get()).isGreaterThanOrEqualTo(7200);
        assertThat(goals).isEqualTo(engine.match().goals());
        assertThat(s.goals()).isEqualTo(goals);
        assertThat(s.robots()).hasSize(10);
        assertThat(engine.counters().framesSent()).isGreaterThanOrEqualTo(7201);
    }
}
