package org.smas.coach.passes;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.function.IntPredicate;
import org.junit.jupiter.api.Test;
import org.smas.coach.CoachConfig;
import org.smas.coach.Frames;
import org.smas.coach.decisions.Decision;
import org.smas.coach.decisions.DecisionCycle;
import org.smas.coach.world.WorldModel;
import org.smas.geom.Field;
import org.smas.protocol.Side;

class PassPlannerTest {

    private static final IntPredicate ALL = id -> true;
    private final PassPlanner planner = new PassPlanner();

    /** Ball at the centre, carrier 6 on it, candidate 7 up and ahead, one opponent far behind. */
    private static WorldModel clearLane() {
        return new WorldModel(Side.WEST).placeBall(0, 0).placeOurs(6, -0.05, 0).placeOurs(7, 0.6, 0.3)
                .placeOurs(10, -1.3, 0).placeTheirs(11, -1.0, 0.6);
    }

    @Test
    void clearLaneGivesAPass() {
        assertThat(planner.plan(clearLane(), ALL)).isEqualTo(new PassPlanner.PassPlan(6, 7));
    }

    @Test
    void opponentInTheShootingTriangleSpoilsThePosition() {
        WorldModel w = clearLane().placeTheirs(12, 1.1, 0.1);
        assertThat(PassPlanner.goodPosition(w, 0.6, 0.3)).isFalse();
        assertThat(planner.plan(w, ALL)).isNull();
    }

    @Test
    void opponentInThePassingAreaBlocksThePass() {
        WorldModel w = clearLane().placeTheirs(12, 0.5, 0.2);
        assertThat(PassPlanner.goodPosition(w, 0.6, 0.3)).isTrue();
        assertThat(PassPlanner.clearPassingArea(w, 0, 0, 0.6, 0.3)).isFalse();
        assertThat(planner.plan(w, ALL)).isNull();
    }

    @Test
    void opponentOutsideBothTrianglesDoesNotBlock() {
        WorldModel w = clearLane().placeTheirs(12, 0.5, -0.3).placeTheirs(13, 1.2, 0.6);
        assertThat(planner.plan(w, ALL)).isEqualTo(new PassPlanner.PassPlan(6, 7));
    }

    @Test
    void candidateMustBeAheadOfTheBall() {
        WorldModel w = new WorldModel(Side.WEST).placeBall(0, 0).placeOurs(6, -0.05, 0).placeOurs(7, -0.3, 0.3)
                .placeTheirs(11, -1.0, 0.6);
        assertThat(planner.plan(w, ALL)).isNull();
        // level with the ball is not ahead either
        w.placeOurs(7, 0.0, 0.3);
        assertThat(planner.plan(w, ALL)).isNull();
        w.placeOurs(7, 0.01, 0.3);
        assertThat(planner.plan(w, ALL)).isEqualTo(new PassPlanner.PassPlan(6, 7));
    }

    @Test
    void firstSuitableCandidateInIdOrderIsChosen() {
        WorldModel both = clearLane().placeOurs(8, 0.7, -0.3);
        assertThat(planner.plan(both, ALL)).isEqualTo(new PassPlanner.PassPlan(6, 7));
        both.placeTheirs(12, 0.5, 0.2); // blocks 7's lane only
        assertThat(planner.plan(both, ALL)).isEqualTo(new PassPlanner.PassPlan(6, 8));
    }

    @Test
    void noPassWhenTheyControlTheBall() {
        WorldModel w = clearLane().placeTheirs(12, 0.03, 0.0);
        assertThat(w.weControlBall()).isFalse();
        assertThat(planner.plan(w, ALL)).isNull();
    }

    @Test
    void robotsWithoutPermitTakeNoPart() {
        assertThat(planner.plan(clearLane(), id -> id != 7)).isNull();
        assertThat(planner.plan(clearLane(), id -> id != 6)).isNull();
    }

    @Test
    void postRuleOutsideTheBallTriangle() {
        assertThat(PassPlanner.passPostY(0, 0, 0.6, 0.3)).isEqualTo(Field.GOAL_HALF_WIDTH);
        assertThat(PassPlanner.passPostY(0, 0, 0.6, -0.3)).isEqualTo(-Field.GOAL_HALF_WIDTH);
    }

    @Test
    void postRuleInsideTheBallTriangleIsTheOtherWayRound() {
        assertThat(PassPlanner.passPostY(0, 0, 0.6, 0.05)).isEqualTo(-Field.GOAL_HALF_WIDTH);
        assertThat(PassPlanner.passPostY(0, 0, 0.6, -0.05)).isEqualTo(Field.GOAL_HALF_WIDTH);
    }

    @Test
    void insideCandidateIsCheckedAgainstTheFarPost() {
        // candidate inside (ball, posts) and above the ball: P = lower post, so an opponent in the
        // triangle towards the upper post does not block
        WorldModel w = new WorldModel(Side.WEST).placeBall(0, 0).placeOurs(6, -0.05, 0).placeOurs(7, 0.6, 0.05)
                .placeTheirs(11, 0.9, 0.15);
        assertThat(PassPlanner.goodPosition(w, 0.6, 0.05)).isTrue();
        assertThat(planner.plan(w, ALL)).isEqualTo(new PassPlanner.PassPlan(6, 7));
        // while one in the triangle towards the lower post does
        w.placeTheirs(12, 0.9, -0.1);
        assertThat(planner.plan(w, ALL)).isNull();
    }

    @Test
    void eastTeamPlansInItsOwnDirection() {
        // wire coordinates: east attacks −x; carrier 11 at the ball, 12 ahead of it towards the west goal
        DecisionCycle cycle = new DecisionCycle(CoachConfig.builder().side(Side.EAST).build());
        Decision d = cycle.onFrame(Frames.frame().ball(0, 0).robot(11, 0.045, 0.022).robot(12, -0.6, -0.3)
                .robot(15, 1.3, 0).robot(6, 1.0, -0.6).tag(1), ALL);
        assertThat(d.pass()).isEqualTo(new PassPlanner.PassPlan(11, 12));
    }
}
