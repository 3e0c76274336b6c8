package org.smas.coach.passes;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import java.util.function.IntPredicate;
import org.junit.jupiter.api.Test;
import org.smas.coach.world.WorldModel;
import org.smas.geom.BallPhysics;
import org.smas.protocol.Side;

class WorthwhilePassTest {

    private static final IntPredicate ALL = id -> true;
    private final PassPlanner design = new PassPlanner(new DesignPass());
    private final PassPlanner smart = new PassPlanner(new WorthwhilePass());

    /** Ball at the centre, carrier 6 just behind it, 7 up ahead 0.67 away and open, everyone else far off. */
    private static WorldModel openPass() {
        return new WorldModel(Side.WEST).placeBall(0, 0).placeOurs(6, -0.05, 0).placeOurs(7, 0.6, 0.3)
                .placeOurs(10, -1.3, 0).placeTheirs(11, -1.0, 0.6);
    }

    @Test
    void anOpenShortPassAheadIsMadeByBothPolicies() {
        PassPlanner.PassPlan plan = new PassPlanner.PassPlan(6, 7);
        assertThat(design.plan(openPass(), ALL)).isEqualTo(plan);
        assertThat(smart.plan(openPass(), ALL)).isEqualTo(plan);
    }

    @Test
    void theBlockerBesideTheirGoalieIsNoReceiver() {
        // 8 parks beside their goalie; the pattern matches (nothing in its triangles), but it is far and marked
        WorldModel w = new WorldModel(Side.WEST).placeBall(0, 0).placeOurs(6, -0.05, 0)
                .placeOurs(8, 1.25, 0.15).placeTheirs(11, 1.32, 0.24).placeTheirs(12, -1.0, 0.6);
        assertThat(design.plan(w, ALL)).isEqualTo(new PassPlanner.PassPlan(6, 8));
        assertThat(smart.plan(w, ALL)).isNull();
    }

    @Test
    void anOpponentNearThePathSpoilsIt() {
        // outside the design's passing triangle, but it reaches the slow ball's path long before the ball does
        WorldModel w = openPass().placeTheirs(12, 0.25, 0.25);
        assertThat(PassPlanner.clearPassingArea(w, 0, 0, 0.6, 0.3)).isTrue();
        assertThat(design.plan(w, ALL)).isEqualTo(new PassPlanner.PassPlan(6, 7));
        assertThat(smart.plan(w, ALL)).isNull();
    }

    @Test
    void aCarrierThatMustWalkRoundTheBallDoesNotPass() {
        WorldModel w = openPass().placeOurs(6, 0.05, -0.05);
        assertThat(design.plan(w, ALL)).isEqualTo(new PassPlanner.PassPlan(6, 7));
        assertThat(smart.plan(w, ALL)).isNull();
    }

    @Test
    void noPassFromDeepInOurHalfOrIntoShootingRange() {
        WorldModel deep = new WorldModel(Side.WEST).placeBall(-0.8, 0).placeOurs(6, -0.85, 0)
                .placeOurs(7, -0.2, 0.3).placeTheirs(11, 1.0, 0.6);
        assertThat(design.plan(deep, ALL)).isEqualTo(new PassPlanner.PassPlan(6, 7));
        assertThat(smart.plan(deep, ALL)).isNull();
        WorldModel close = new WorldModel(Side.WEST).placeBall(0.6, 0).placeOurs(6, 0.55, 0)
                .placeOurs(7, 1.1, 0.25).placeTheirs(11, -1.0, 0.6);
        assertThat(design.plan(close, ALL)).isEqualTo(new PassPlanner.PassPlan(6, 7));
        assertThat(smart.plan(close, ALL)).isNull();
    }

    @Test
    void aTeammateOnThePathSpoilsIt() {
        // 9 stands on the path to 7 (and may get the pass itself, being open and ahead)
        WorldModel w = openPass().placeOurs(9, 0.3, 0.15);
        assertThat(design.plan(w, ALL)).isEqualTo(new PassPlanner.PassPlan(6, 7));
        assertThat(smart.plan(w, ALL)).isNotEqualTo(new PassPlanner.PassPlan(6, 7));
    }

    @Test
    void ballTimeFollowsTheKickAndTheFriction() {
        // s = 0.5 t − 0.05 t²: 0.45 units take 1 s; the full 1.25 units take 5 s
        assertThat(BallPhysics.ballTime(0.45)).isCloseTo(1.0, within(1e-9));
        assertThat(BallPhysics.ballTime(1.25)).isCloseTo(5.0, within(1e-9));
    }

    @Test
    void policyNamesParse() {
        assertThat(PassPolicy.parse("Smart")).isEqualTo(PassPolicy.SMART);
        assertThat(PassPolicy.parse("design")).isEqualTo(PassPolicy.DESIGN);
        assertThatThrownBy(() -> PassPolicy.parse("clever")).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("design, smart or rated");
    }

    @Test
    void eachPolicyHasItsRater() {
        assertThat(PassPolicy.DESIGN.rater(PassRules.DEFAULT)).isInstanceOf(DesignPass.class);
        assertThat(PassPolicy.SMART.rater(PassRules.DEFAULT)).isInstanceOf(WorthwhilePass.class);
        assertThat(PassPolicy.RATED.rater(PassRules.DEFAULT)).isInstanceOf(PassRating.class);
        // only the design counts their keeper in its goal area in the triangles
        assertThat(PassPolicy.DESIGN.rater(PassRules.DEFAULT).exemptsKeeper()).isFalse();
        assertThat(PassPolicy.SMART.rater(PassRules.DEFAULT).exemptsKeeper()).isTrue();
        assertThat(PassPolicy.RATED.rater(PassRules.DEFAULT).exemptsKeeper()).isTrue();
    }
}
