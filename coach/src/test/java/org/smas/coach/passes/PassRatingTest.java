package org.smas.coach.passes;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.function.IntPredicate;
import org.junit.jupiter.api.Test;
import org.smas.coach.CoachConfig;
import org.smas.coach.Frames;
import org.smas.coach.decisions.DecisionCycle;
import org.smas.coach.world.WorldModel;
import org.smas.geom.BallPhysics;
import org.smas.protocol.Side;

class PassRatingTest {

    private static final IntPredicate ALL = id -> true;
    private final PassPlanner rated = new PassPlanner(new PassRating());
    private final PassRating rating = new PassRating();

    /** Ball at the centre, carrier 6 behind it on the pass line, 7 up ahead 0.67 away and open, the rest far off. */
    private static WorldModel openPass() {
        return new WorldModel(Side.WEST).placeBall(0, 0).placeOurs(6, -0.045, -0.022).placeOurs(7, 0.6, 0.3)
                .placeOurs(10, -1.3, 0).placeTheirs(11, -1.0, 0.6);
    }

    @Test
    void anOpenPassAheadIsMadeAndCaughtOnItsLine() {
        WorldModel w = openPass();
        assertThat(rated.plan(w, ALL)).isEqualTo(new PassPlanner.PassPlan(6, 7));
        PassRating.Rating r = rating.rate(w, w.ourSlot(6), w.ourSlot(7));
        assertThat(r).isNotNull();
        // the receiver meets the ball before it arrives where the receiver stands: short of 0.67 along the line
        assertThat(r.catchS()).isLessThan(Math.hypot(0.6, 0.3));
        assertThat(r.catchY() / r.catchX()).isCloseTo(0.5, within(1e-9));
        assertThat(r.marginS()).isGreaterThan(PassRules.DEFAULT_MARGIN_S);
    }

    @Test
    void aCarrierThatMustWalkRoundTheBallFirstPlansNoPass() {
        // the same open pass, the carrier straight behind the ball towards their goal: 27° off the pass line
        WorldModel w = openPass().placeOurs(6, -0.05, 0);
        assertThat(rated.plan(w, ALL)).isNull();
        // lined up within a few degrees it is on
        double a = Math.atan2(0.3, 0.6) + Math.toRadians(4);
        assertThat(rated.plan(w.placeOurs(6, -0.05 * Math.cos(a), -0.05 * Math.sin(a)), ALL))
                .isEqualTo(new PassPlanner.PassPlan(6, 7));
    }

    @Test
    void theLineUpIsTheCoachsChoice() {
        // the carrier 8° off the pass line: within the default 9°, not within 6°; opponent 12 near enough to the lane
        // that no open pass (which asks for 0.3 s) is made instead
        double a = Math.atan2(0.3, 0.6) + Math.toRadians(8);
        WorldModel w = openPass().placeOurs(6, -0.05 * Math.cos(a), -0.05 * Math.sin(a)).placeTheirs(12, 0.3, -0.2);
        assertThat(rated.plan(w, ALL)).isEqualTo(new PassPlanner.PassPlan(6, 7));
        assertThat(new PassPlanner(new PassRating(PassRules.DEFAULT_MARGIN_S, 6)).plan(w, ALL)).isNull();
        double x = -0.05 * Math.cos(a), y = -0.05 * Math.sin(a);
        CoachConfig config = CoachConfig.builder().passLineUpDeg(6).build();
        assertThat(new DecisionCycle(config).onFrame(Frames.frame().ball(0, 0).robot(6, x, y).robot(7, 0.6, 0.3)
                .robot(10, -1.3, 0).robot(11, -1.0, 0.6).robot(12, 0.3, -0.2).tag(1), ALL).pass()).isNull();
        assertThat(new DecisionCycle(CoachConfig.builder().build()).onFrame(Frames.frame().ball(0, 0).robot(6, x, y)
                .robot(7, 0.6, 0.3).robot(10, -1.3, 0).robot(11, -1.0, 0.6).robot(12, 0.3, -0.2).tag(1), ALL).pass())
                .isEqualTo(new PassPlanner.PassPlan(6, 7));
    }

    /**
     * The open pass of {@link #openPass()} with a marker 0.25 goal-side of the receiver, in its §4 triangle (at 0.15 it
     * would lose only 0.27 s to the ball, at 0.2 0.43 s).
     */
    private static WorldModel markedReceiver() {
        return openPass().placeTheirs(13, 0.83, 0.21);
    }

    @Test
    void aMarkedReceiverThatNoOneCanReachFirstGetsAnOpenPass() {
        WorldModel w = markedReceiver();
        assertThat(PassPlanner.goodPosition(w, 0.6, 0.3, true)).isFalse();
        assertThat(rating.worthwhile(w, w.ourSlot(6), w.ourSlot(7))).isTrue();
        assertThat(rated.plan(w, ALL)).isEqualTo(new PassPlanner.PassPlan(6, 7));
        // the design's rule knows no open pass
        assertThat(new PassPlanner(new DesignPass()).plan(w, ALL)).isNull();
    }

    @Test
    void anOpenPassAsksForAWideMarginAndALongPass() {
        // an opponent that loses only 0.06 s to the ball: enough for a §4 pass, not for an open one
        WorldModel contested = markedReceiver().placeTheirs(12, 0.3, -0.2);
        double margin = rating.rate(contested, contested.ourSlot(6), contested.ourSlot(7)).marginS();
        assertThat(margin).isBetween(PassRules.DEFAULT_MARGIN_S, PassRating.OPEN_MARGIN_S);
        assertThat(rated.plan(contested, ALL)).isNull();
        // a receiver 0.4 from the ball would meet it before it has travelled 0.25: no pass
        WorldModel near = markedReceiver().placeOurs(7, 0.358, 0.179).placeTheirs(13, 0.555, 0.144);
        assertThat(rated.plan(near, ALL)).isNull();
        // nor a receiver deep in our half
        WorldModel deep = new WorldModel(Side.WEST).placeBall(-0.5, 0).placeOurs(6, -0.55, 0)
                .placeOurs(7, -0.65, 0.6).placeOurs(10, -1.3, 0).placeTheirs(11, 1.0, 0.6);
        assertThat(rated.plan(deep, ALL)).isNull();
    }

    @Test
    void anOpponentThatReachesThePathFirstSpoilsIt() {
        WorldModel w = openPass().placeTheirs(12, 0.25, 0.25);
        PassRating.Rating r = rating.rate(w, w.ourSlot(6), w.ourSlot(7));
        assertThat(r).isNotNull();
        assertThat(r.marginS()).isLessThan(PassRules.DEFAULT_MARGIN_S);
        assertThat(rated.plan(w, ALL)).isNull();
    }

    @Test
    void theMarginIsTheCoachsChoice() {
        WorldModel w = openPass().placeTheirs(12, 0.25, 0.25);
        double margin = rating.rate(w, w.ourSlot(6), w.ourSlot(7)).marginS();
        double lineUp = PassRules.DEFAULT_LINE_UP_DEG;
        assertThat(new PassPlanner(new PassRating(margin + 0.01, lineUp)).plan(w, ALL)).isNull();
        assertThat(new PassPlanner(new PassRating(margin - 0.01, lineUp)).plan(w, ALL))
                .isEqualTo(new PassPlanner.PassPlan(6, 7));
        CoachConfig config = CoachConfig.builder().passMarginS(margin - 0.01).build();
        assertThat(new DecisionCycle(config).onFrame(Frames.frame().ball(0, 0).robot(6, -0.045, -0.022)
                .robot(7, 0.6, 0.3).robot(10, -1.3, 0).robot(11, -1.0, 0.6).robot(12, 0.25, 0.25).tag(1), ALL).pass())
                .isEqualTo(new PassPlanner.PassPlan(6, 7));
    }

    @Test
    void anOpponentFarFromThePathLeavesItOn() {
        WorldModel w = openPass().placeTheirs(12, 0.3, -0.45);
        assertThat(rated.plan(w, ALL)).isEqualTo(new PassPlanner.PassPlan(6, 7));
    }

    @Test
    void aPassThatLosesGroundOrLeavesTheFieldIsNotOn() {
        WorldModel backwards = new WorldModel(Side.WEST).placeBall(0, 0.6).placeOurs(6, -0.05, 0.6)
                .placeOurs(7, 0.05, -0.3).placeTheirs(11, -1.0, 0.6);
        assertThat(rating.rate(backwards, backwards.ourSlot(6), backwards.ourSlot(7))).isNull();
        WorldModel far = openPass().placeOurs(7, 1.1, 0.1);
        assertThat(rating.rate(far, far.ourSlot(6), far.ourSlot(7))).isNull();
    }

    @Test
    void ballTimeFollowsTheRollingDeceleration() {
        // s = v t − a t² / 2 with v = 0.5, a = 0.1: 1 s rolls 0.45, and 1.25 is never reached before it stops
        assertThat(BallPhysics.ballTime(0.45)).isCloseTo(1.0, within(1e-12));
        assertThat(BallPhysics.ballTime(1.3)).isInfinite();
    }
}
