package org.smas.transport.fault;

import static org.assertj.core.api.Assertions.assertThat;
import static org.awaitility.Awaitility.await;

import java.time.Duration;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.concurrent.Executors;
import java.util.concurrent.ScheduledExecutorService;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;

class FaultInjectorTest {
    private final ScheduledExecutorService loop = Executors.newSingleThreadScheduledExecutor();

    @AfterEach
    void stop() {
        loop.shutdownNow();
    }

    private List<Integer> deliver(FaultInjector f, int n) {
        List<Integer> got = Collections.synchronizedList(new ArrayList<>());
        for (int i = 0; i < n; i++) {
            int k = i;
            f.submit(() -> got.add(k));
        }
        return got;
    }

    @Test
    void noFaultsDeliversEverythingAtOnceInOrder() {
        FaultInjector f = new FaultInjector(FaultSpec.NONE, 1, loop);
        List<Integer> got = deliver(f, 100);
        assertThat(got).hasSize(100).isSorted();
        assertThat(f.stats()).isEqualTo(new FaultStats(100, 0, 0, 0, 0, 0));
    }

    @Test
    void lossRateIsNearTheSpecAndTheSameSeedLosesTheSameMessages() {
        FaultSpec spec = FaultSpec.parse("loss=0.2");
        List<Integer> a = deliver(new FaultInjector(spec, 42, loop), 10_000);
        List<Integer> b = deliver(new FaultInjector(spec, 42, loop), 10_000);
        List<Integer> c = deliver(new FaultInjector(spec, 43, loop), 10_000);
        assertThat(a).hasSizeBetween(7_700, 8_300).isEqualTo(b).isNotEqualTo(c);
    }

    @Test
    void itLosesAndDuplicatesTheMessagesItsFatesSay() {
        // the in-process engine draws from FaultFates directly: the same seed must deal the same fates
        FaultSpec spec = FaultSpec.parse("loss=0.2,dup=0.1");
        List<Integer> got = deliver(new FaultInjector(spec, 7, loop), 2_000);
        FaultFates fates = new FaultFates(spec, 7);
        List<Integer> expected = new ArrayList<>();
        for (int i = 0; i < 2_000; i++) {
            FaultFates.Fate fate = fates.next();
            if (!fate.lost()) {
                expected.add(i);
                if (fate.duplicated()) {
                    expected.add(i);
                }
            }
        }
        assertThat(got).isEqualTo(expected).hasSizeBetween(1_700, 1_900);
    }

    @Test
    void delayedMessagesArriveLateButInOrder() {
        FaultInjector f = new FaultInjector(FaultSpec.parse("delay=20ms,jitter=15ms"), 3, loop);
        long t0 = System.nanoTime();
        List<Integer> got = deliver(f, 200);
        assertThat(got.size()).isLessThan(200);
        await().atMost(Duration.ofSeconds(5)).until(() -> got.size() == 200);
        assertThat(System.nanoTime() - t0).isGreaterThanOrEqualTo(Duration.ofMillis(5).toNanos());
        assertThat(List.copyOf(got)).isSorted();
        assertThat(f.stats().delayed()).isPositive();
    }

    @Test
    void duplicatesAndReorderingHappenAtTheirRates() {
        FaultInjector f = new FaultInjector(FaultSpec.parse("delay=1ms,dup=0.1,reorder=0.1"), 5, loop);
        List<Integer> got = deliver(f, 2_000);
        await().atMost(Duration.ofSeconds(5)).until(() -> got.size() == 2_000 + f.stats().duplicated());
        FaultStats s = f.stats();
        assertThat(s.duplicated()).isBetween(120L, 280L);
        assertThat(s.reordered()).isBetween(120L, 280L);
        assertThat(List.copyOf(got)).isNotEqualTo(new ArrayList<>(new java.util.TreeSet<>(got)));
        assertThat(new java.util.HashSet<>(got)).hasSize(2_000);
    }

    @Test
    void aShutDownExecutorCountsFailuresInsteadOfThrowing() {
        ScheduledExecutorService dead = Executors.newSingleThreadScheduledExecutor();
        dead.shutdownNow();
        FaultInjector f = new FaultInjector(FaultSpec.parse("delay=1ms"), 1, dead);
        deliver(f, 3);
        assertThat(f.stats().failed()).isEqualTo(3);
    }
}
