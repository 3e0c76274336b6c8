package org.smas.sim.stats;

import org.smas.report.PassCounts;
import org.smas.report.PassRecord;
import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

class PassTrackerTest {

    /** The ball's place after a step: {@code x} along the field, on the centre line. */
    private static void step(PassTracker t, long tick, int touchedBy, int kickedBy, boolean leftPlay, double x) {
        t.onStep(tick, touchedBy, kickedBy, leftPlay, x, 0);
    }

    /** A pass on the order planned at {@code planned}, kicked from {@code fromX}, ended by a touch at {@code toX}. */
    private static void pass(PassTracker t, int passer, int receiver, long planned, long kick, double fromX, long end,
                             int toucher, double toX) {
        t.passStarted(passer, receiver, kick, 0.5, planned);
        step(t, kick, passer, passer, false, fromX);
        step(t, end, toucher, 0, false, toX);
    }

    @Test
    void countsCompletionsInterceptionsAndTimeouts() {
        PassTracker t = new PassTracker(100);
        t.passStarted(8, 7, 1);
        step(t, 1, 8, 8, false, 0);
        step(t, 2, 8, 0, false, 0.01);
        step(t, 30, 7, 0, false, 0.5);
        t.passStarted(7, 9, 41);
        step(t, 41, 7, 7, false, 0.5);
        step(t, 50, 6, 0, false, 0.9);
        t.passStarted(9, 6, 61);
        step(t, 61, 9, 9, false, 0.9);
        step(t, 70, 12, 0, false, 0.5);
        t.passStarted(6, 8, 81, 0.9, 75);
        step(t, 81, 6, 6, false, 0.5);
        step(t, 89, 0, 0, false, 1.4);
        step(t, 90, 0, 0, true, 0); // a goal: the ball was put back on the centre spot
        t.passStarted(6, 8, 101, 0.9, 95); // the same pair again, on a new order
        step(t, 101, 6, 6, false, 0);
        step(t, 202, 0, 0, false, -0.3);
        assertThat(t.counts()).isEqualTo(new PassCounts(5, 1, 1, 1, 1, 1));
        // out of play: the travel is to the ball's last place in play, not to where the goal put it
        assertThat(t.records().get(3).travel()).isEqualTo(0.9);
    }

    @Test
    void aBlockedPassKickedAgainOnTheSameOrderIsOnePass() {
        // --pass-policy design: the ball is blocked by an opponent at once, the passer kicks it again within its
        // pass window: one order, so one pass (it was counted as a second pass)
        PassTracker t = new PassTracker(200);
        t.passStarted(9, 7, 130, 0.8, 112);
        step(t, 130, 9, 9, false, 0.30);
        step(t, 131, 12, 0, false, 0.60); // their 12 blocks it: intercepted
        t.passStarted(9, 7, 133, 0.8, 112); // the passer kicks the blocked ball again, same order
        step(t, 133, 9, 9, false, 0.58);
        step(t, 150, 7, 0, false, 1.0);
        assertThat(t.passes()).extracting(PassTracker.Pass::outcome).containsExactly(PassTracker.Outcome.INTERCEPTED);
        assertThat(t.counts()).isEqualTo(new PassCounts(1, 0, 0, 1, 0, 0));
        // a new order for the same pair is a new pass
        pass(t, 9, 7, 290, 300, 0, 320, 7, 0.7);
        assertThat(t.counts()).isEqualTo(new PassCounts(2, 1, 0, 1, 0, 0));
    }

    @Test
    void withNoCopyOfTheOrderTheSamePairAgainWithinTheTimeLimitIsTheSamePass() {
        PassTracker t = new PassTracker(200);
        t.passStarted(9, 7, 130);
        step(t, 130, 9, 9, false, 0.30);
        step(t, 131, 12, 0, false, 0.60);
        t.passStarted(9, 7, 133);
        step(t, 133, 9, 9, false, 0.58);
        assertThat(t.open()).isFalse();
        t.passStarted(9, 7, 400); // past the time limit of the first kick: another order
        assertThat(t.open()).isTrue();
    }

    @Test
    void aPassShorterThanAQuarterIsReportedApartAndAnOpenOneIsNotKicked() {
        PassTracker t = new PassTracker(200);
        // the passer dribbled up to the receiver and touched the ball over: 0.1
        pass(t, 9, 7, 5, 10, 0.40, 14, 7, 0.50);
        // a pass of exactly 0.25 counts
        pass(t, 7, 9, 35, 40, 0.50, 50, 9, 0.75);
        // a pass still rolling at the final whistle (only the passer has touched it since)
        pass(t, 9, 8, 80, 90, 0.75, 91, 9, 0.76);
        // the open one is robot 9's, so its side's figures can count it
        assertThat(t.counts()).isEqualTo(new PassCounts(1, 1, 0, 0, 0, 0, 1, 1, 9));
        assertThat(t.records()).extracting(PassRecord::travel, PassRecord::shortPass)
                .containsExactly(org.assertj.core.groups.Tuple.tuple(0.1, true),
                        org.assertj.core.groups.Tuple.tuple(0.25, false));
        assertThat(t.records().get(0).outcome()).isEqualTo("completed");
    }

    @Test
    void aPassNamesTheTickItWasPlannedAsWellAsKicked() {
        PassTracker t = new PassTracker(200);
        pass(t, 9, 7, 112, 130, 0, 150, 7, 0.5);
        pass(t, 8, 6, -1, 300, 0.5, 320, 6, 0); // no copy of the order: unknown
        assertThat(t.passes()).extracting(PassTracker.Pass::plannedTick).containsExactly(112L, -1L);
        assertThat(t.records().get(0)).extracting(PassRecord::plannedTick, PassRecord::kickTick)
                .containsExactly(112L, 130L);
        assertThat(t.records().get(1).plannedTick()).isNull();
    }
}
