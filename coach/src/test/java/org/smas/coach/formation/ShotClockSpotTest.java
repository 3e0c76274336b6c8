package org.smas.coach.formation;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.function.IntPredicate;
import org.junit.jupiter.api.Test;
import org.smas.coach.CoachConfig;
import org.smas.coach.Frames;
import org.smas.coach.decisions.Decision;
import org.smas.coach.decisions.DecisionCycle;
import org.smas.coach.world.WorldModel;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.Side;
import org.smas.protocol.SupportSpot;

class ShotClockSpotTest {
    private static final IntPredicate FIELD_PLAYERS = s -> s != 4; // slot 4 (robot 10) keeps goal
    private static final long SEND_AT = ShotClockSpot.CLOCK_FRAMES - ShotClockSpot.LEAD_FRAMES;

    /** Our players in slots 0–4 (robots 6–10), the ball in their corner: slot 1 is our nearest to it. */
    private static WorldModel scramble() {
        return new WorldModel(Side.WEST).placeOurs(6, -0.5, 0.1).placeOurs(7, 1.1, 0.6).placeOurs(8, -0.3, -0.5)
                .placeOurs(9, 0.9, 0.1).placeOurs(10, -1.3, 0).placeBall(1.2, 0.7);
    }

    private static boolean[] none() {
        return new boolean[ObjectIds.TEAM_SIZE];
    }

    @Test
    void shortlyBeforeTheClockRunsOutTheFreePlayerNearestTheCentreIsSent() {
        ShotClockSpot spot = new ShotClockSpot();
        WorldModel w = scramble();
        for (long n = 0; n < SEND_AT; n++) {
            boolean[] told = none();
            spot.update(w, n, true, FIELD_PLAYERS, told);
            assertThat(told).as("frame %d", n).containsOnly(false);
        }
        boolean[] told = none();
        spot.update(w, SEND_AT, true, FIELD_PLAYERS, told);
        assertThat(spot.holds(0)).as("robot 6, the nearest to the spot").isTrue();
        assertThat(told).containsExactly(true, false, false, false, false);
    }

    @Test
    void theBallBackAtTheCentreReleasesTheHolderAndStartsTheClockAgain() {
        ShotClockSpot spot = new ShotClockSpot();
        WorldModel w = scramble();
        for (long n = 0; n <= SEND_AT; n++) {
            spot.update(w, n, true, FIELD_PLAYERS, none());
        }
        w.placeBall(0, 0);
        boolean[] told = none();
        spot.update(w, SEND_AT + 1, true, FIELD_PLAYERS, told);
        assertThat(spot.holds(0)).isFalse();
        assertThat(told[0]).as("its instruction without the spot ends it").isTrue();
        w.placeBall(1.2, 0.7);
        for (long n = SEND_AT + 2; n < 2 * SEND_AT; n++) {
            spot.update(w, n, true, FIELD_PLAYERS, none());
        }
        assertThat(spot.holds(0)).as("a fresh minute on the clock").isFalse();
    }

    @Test
    void ourNearestToTheBallAndPlayersNotEligibleAreNeverSent() {
        ShotClockSpot spot = new ShotClockSpot();
        WorldModel w = scramble();
        IntPredicate onlyTheOneAtTheBall = s -> s == 1;
        for (long n = 0; n <= SEND_AT + 10; n++) {
            spot.update(w, n, true, onlyTheOneAtTheBall, none());
        }
        for (int s = 0; s < ObjectIds.TEAM_SIZE; s++) {
            assertThat(spot.holds(s)).as("slot %d", s).isFalse();
        }
    }

    @Test
    void nobodyIsSentUnlessWantedAndAHolderIsCalledBackWhenNoLongerWanted() {
        ShotClockSpot spot = new ShotClockSpot();
        WorldModel w = scramble();
        for (long n = 0; n <= SEND_AT; n++) {
            spot.update(w, n, false, FIELD_PLAYERS, none());
        }
        assertThat(spot.holds(0)).isFalse();
        spot.update(w, SEND_AT + 1, true, FIELD_PLAYERS, none());
        assertThat(spot.holds(0)).isTrue();
        boolean[] told = none();
        spot.update(w, SEND_AT + 2, false, FIELD_PLAYERS, told);
        assertThat(spot.holds(0)).isFalse();
        assertThat(told[0]).isTrue();
    }

    /** Against man-markers the adaptive coach sends a player to the centre spot, in field coordinates. */
    @Test
    void theAdaptiveCoachKeepsTheCentreAgainstManMarkers() {
        DecisionCycle cycle = new DecisionCycle(CoachConfig.builder().formation(Formation.ADAPTIVE).build());
        SupportSpot sent = null;
        long at = -1;
        for (int k = 1; k <= MarkingWatch.FIRST_FRAMES + 5 && sent == null; k++) {
            Decision d = cycle.onFrame(markedWithTheBallInTheirCorner().tag(k), id -> true);
            if (!d.spots().isEmpty()) {
                sent = d.spots().get(0);
                at = k;
            }
        }
        assertThat(sent).as("sent once the watch sees the marking, the clock being low by then").isNotNull();
        assertThat(at).isEqualTo(MarkingWatch.FIRST_FRAMES);
        assertThat(sent).isEqualTo(new SupportSpot(6, ShotClockSpot.SPOT_X, ShotClockSpot.SPOT_Y));
    }

    @Test
    void theAdaptiveCoachLeavesTheCentreAloneAgainstOtherPlay() {
        DecisionCycle cycle = new DecisionCycle(CoachConfig.builder().formation(Formation.ADAPTIVE).build());
        Frames loose = Frames.frame().ball(1.2, 0.7).robot(6, -0.6, 0.4).robot(7, 0.6, 0.4).robot(8, -0.6, -0.4)
                .robot(9, 0.6, -0.4).robot(10, -1.3, 0).robot(15, 1.3, 0);
        for (int k = 1; k <= 2 * MarkingWatch.FIRST_FRAMES; k++) {
            assertThat(cycle.onFrame(loose.tag(k), id -> true).spots()).as("frame %d", k).isEmpty();
        }
    }

    /** Each of our field players with an opponent goal-side of it, the ball in their corner. */
    private static Frames markedWithTheBallInTheirCorner() {
        double[][] ours = {{-0.6, 0.4}, {0.6, 0.4}, {-0.6, -0.4}, {0.6, -0.4}};
        Frames f = Frames.frame().ball(1.2, 0.7).robot(10, -1.3, 0).robot(15, 1.3, 0);
        for (int i = 0; i < ours.length; i++) {
            f = f.robot(6 + i, ours[i][0], ours[i][1]).robot(11 + i, ours[i][0] + 0.15, ours[i][1]);
        }
        return f;
    }
}
