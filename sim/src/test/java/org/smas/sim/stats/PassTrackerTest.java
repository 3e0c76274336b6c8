package org.smas.sim.stats;

import org.smas.report.PassCounts;
import org.smas.report.PassRecord;
import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

class PassTrackerTest {

    @Test
    void countsCompletionsInterceptionsAndTimeouts() {
        PassTracker t = new PassTracker(100);
        t.passStarted(8, 7, 0);
        t.onStep(1, 8, 8, false);
        t.onStep(2, 8, 0, false);
        t.onStep(30, 7, 0, false);
        t.passStarted(7, 9, 40);
        t.onStep(41, 7, 7, false);
        t.onStep(50, 6, 0, false);
        t.passStarted(9, 6, 60);
        t.onStep(61, 9, 9, false);
        t.onStep(70, 12, 0, false);
        t.passStarted(6, 8, 80);
        t.onStep(81, 6, 6, false);
        t.onStep(90, 0, 0, true);
        t.passStarted(6, 8, 100);
        t.onStep(101, 6, 6, false);
        t.onStep(202, 0, 0, false);
        assertThat(t.counts()).isEqualTo(new PassCounts(5, 1, 1, 1, 1, 1));
    }

    @Test
    void aPassNamesTheTickItWasPlannedAsWellAsKicked() {
        PassTracker t = new PassTracker(200);
        t.passStarted(9, 7, 130, 0.8, 112);
        t.onStep(130, 9, 9, false);
        t.onStep(150, 7, 0, false);
        t.passStarted(8, 6, 300, 0.5); // no copy of the order: unknown
        t.onStep(300, 8, 8, false);
        t.onStep(320, 6, 0, false);
        assertThat(t.passes()).extracting(PassTracker.Pass::plannedTick).containsExactly(112L, -1L);
        assertThat(t.records().get(0)).extracting(PassRecord::plannedTick, PassRecord::kickTick)
                .containsExactly(112L, 130L);
        assertThat(t.records().get(1).plannedTick()).isNull();
    }
}
