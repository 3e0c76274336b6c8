package org.smas.coach.roles;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.ArrayList;
import java.util.List;
import java.util.function.IntPredicate;
import org.junit.jupiter.api.Test;
import org.smas.coach.CoachConfig;
import org.smas.coach.Frames;
import org.smas.coach.decisions.Decision;
import org.smas.coach.decisions.DecisionCycle;
import org.smas.coach.formation.Formation;
import org.smas.coach.world.WorldModel;
import org.smas.geom.Field;
import org.smas.protocol.PlayerInstruction;
import org.smas.protocol.Side;
import org.smas.protocol.Strategy;

class GoalieSwapTest {

    private static final IntPredicate ALL = id -> true;
    private static final double GOAL_X = -Field.HALF_LENGTH;

    /**
     * The design's worked case with west ids: goalie 10 (player number 0) drifts out to cover the lower
     * edge of the goal while backup 6 tracks the ball towards the goal centre. The swap happens on the first
     * frame where D10 &gt; D6, exactly once, and both hear their new role.
     */
    @Test
    void workedCaseSwapsExactlyOnceAndNotifiesBoth() {
        DecisionCycle cycle = new DecisionCycle(CoachConfig.builder().hysteresisRadii(0)
                .swapRule(GoalieSwap.Rule.DESIGN).formation(Formation.DESIGN).build());
        List<Decision> swaps = new ArrayList<>();
        int expectedFrame = -1;
        int swapFrame = -1;
        for (int k = 0; k <= 40; k++) {
            double t = k / 40.0;
            double gx = GOAL_X + 0.08 + 0.20 * t, gy = -0.30 * t;      // goalie drifts out, down
            double bx = -0.40 - 0.85 * t, by = 0.10 - 0.10 * t;          // backup runs to the goal centre
            if (expectedFrame < 0 && Math.hypot(gx - GOAL_X, gy) > Math.hypot(bx - GOAL_X, by)) {
                expectedFrame = k;
            }
            Decision d = cycle.onFrame(Frames.frame().ball(bx + 0.1, by).robot(10, gx, gy).robot(6, bx, by)
                    .robot(7, 0.2, 0.5).robot(8, 0.6, -0.4).robot(9, 0.1, 0.0).tag(k + 1), ALL);
            if (d.swap() != null) {
                swaps.add(d);
                swapFrame = k;
            }
        }
        assertThat(expectedFrame).as("the situation does make the goalie the farther one").isPositive();
        assertThat(swaps).hasSize(1);
        assertThat(swapFrame).isEqualTo(expectedFrame);
        Decision d = swaps.get(0);
        assertThat(d.swap()).isEqualTo(new GoalieSwap.Swap(6, 10, Strategy.BACKUP, 0));
        assertThat(d.forRobot(6)).isEqualTo(new PlayerInstruction(6, Strategy.GOALIE, 0));
        assertThat(d.forRobot(10)).isEqualTo(new PlayerInstruction(10, Strategy.BACKUP, 0));
        assertThat(cycle.roles().goalie()).isEqualTo(6);
        assertThat(cycle.roles().role(10)).isEqualTo(Strategy.BACKUP);
        assertThat(cycle.swaps()).isEqualTo(1);
    }

    /** The worked case under the safe rule: the ball comes at our goal with the backup, so the goal is not handed over. */
    @Test
    void safeRuleKeepsTheGoalieWhileTheBallThreatens() {
        WorldModel w = new WorldModel(Side.WEST).placeBall(GOAL_X + 0.35, 0).placeOurs(10, GOAL_X + 0.3, -0.3)
                .placeOurs(6, GOAL_X + 0.25, 0);
        RoleBook roles = new RoleBook(Side.WEST);
        assertThat(new GoalieSwap(0, GoalieSwap.Rule.SAFE).decide(w, roles, ALL)).isNull();
        assertThat(new GoalieSwap(0, GoalieSwap.Rule.DESIGN).decide(new WorldModel(Side.WEST)
                .placeBall(GOAL_X + 0.35, 0).placeOurs(10, GOAL_X + 0.3, -0.3).placeOurs(6, GOAL_X + 0.25, 0),
                new RoleBook(Side.WEST), ALL)).isNotNull();
    }

    /**
     * The ball on the centre spot, the goalie wide of its goal and too far to be back before a kick from the spot
     * (0.95 away: 3.7 s against the ball's 2.7 s), the backup near the goal centre: the safe rule swaps as the
     * design does.
     */
    @Test
    void safeRuleSwapsWhenOnlyTheNewGoalieIsHomeInTime() {
        WorldModel w = new WorldModel(Side.WEST).placeBall(0, 0).placeOurs(10, GOAL_X + 0.9, -0.3)
                .placeOurs(6, GOAL_X + 0.2, 0);
        assertThat(GoalieSwap.guardsInTime(w, w.ourDistanceToOwnGoal(w.ourSlot(10)))).isFalse();
        RoleBook roles = new RoleBook(Side.WEST);
        assertThat(new GoalieSwap(0, GoalieSwap.Rule.SAFE).decide(w, roles, ALL))
                .isEqualTo(new GoalieSwap.Swap(6, 10, Strategy.BACKUP, 0));
        assertThat(new GoalieSwap(0, GoalieSwap.Rule.OFF).decide(w, new RoleBook(Side.WEST), ALL)).isNull();
    }

    /**
     * The same, but the goalie only a few steps out of place (0.45 from the goal centre: 2.0 s): it is back before a
     * kick from the centre spot could be, so the safe rule leaves it in goal, where the design hands the goal over.
     */
    @Test
    void safeRuleKeepsAGoalieThatIsBackInTime() {
        WorldModel w = new WorldModel(Side.WEST).placeBall(0, 0).placeOurs(10, GOAL_X + 0.06, -0.45)
                .placeOurs(6, GOAL_X + 0.2, 0);
        assertThat(GoalieSwap.guardsInTime(w, w.ourDistanceToOwnGoal(w.ourSlot(10)))).isTrue();
        assertThat(new GoalieSwap(0, GoalieSwap.Rule.SAFE).decide(w, new RoleBook(Side.WEST), ALL)).isNull();
        assertThat(new GoalieSwap(0, GoalieSwap.Rule.DESIGN).decide(w, new RoleBook(Side.WEST), ALL))
                .isEqualTo(new GoalieSwap.Swap(6, 10, Strategy.BACKUP, 0));
    }

    /** A goalie without a permit guards nothing: under the safe rule too the nearest permitted teammate takes over. */
    @Test
    void safeRuleReplacesAGoalieWithoutPermit() {
        WorldModel w = new WorldModel(Side.WEST).placeBall(0, 0).placeOurs(10, GOAL_X + 0.06, 0)
                .placeOurs(6, GOAL_X + 0.2, 0);
        assertThat(new GoalieSwap(0, GoalieSwap.Rule.SAFE).decide(w, new RoleBook(Side.WEST), id -> id != 10))
                .isEqualTo(new GoalieSwap.Swap(6, 10, Strategy.BACKUP, 0));
    }

    /**
     * The driver chases the ball into our goal mouth while the goalie stands wide of the post, too far to be back in
     * time: the design hands the goal to the driver in the scramble, the safe rule waits until the ball is out of our
     * defending zone, even though the driver is home long before a kicked ball could be.
     */
    @Test
    void safeRuleWaitsUntilTheBallLeavesOurDefendingZone() {
        double deep = GoalieSwap.DEFENDING_ZONE_X - 0.05, out = GoalieSwap.DEFENDING_ZONE_X + 0.05;
        assertThat(new GoalieSwap(0, GoalieSwap.Rule.SAFE).decide(scramble(deep), new RoleBook(Side.WEST), ALL))
                .isNull();
        assertThat(new GoalieSwap(0, GoalieSwap.Rule.DESIGN).decide(scramble(deep), new RoleBook(Side.WEST), ALL))
                .isEqualTo(new GoalieSwap.Swap(8, 10, Strategy.DRIVE_BALL, 0));
        assertThat(new GoalieSwap(0, GoalieSwap.Rule.SAFE).decide(scramble(out), new RoleBook(Side.WEST), ALL))
                .isEqualTo(new GoalieSwap.Swap(8, 10, Strategy.DRIVE_BALL, 0));
    }

    /** Goalie 10 wide of the lower post, driver 8 in the goal mouth, the ball at {@code ballX} near our goal's line. */
    private static WorldModel scramble(double ballX) {
        return new WorldModel(Side.WEST).placeBall(ballX, 0.1).placeOurs(10, GOAL_X + 0.06, -0.5)
                .placeOurs(8, GOAL_X + 0.06, 0.0);
    }

    @Test
    void nearestAlreadyGoalieMeansNoSwap() {
        WorldModel w = new WorldModel(Side.WEST).placeOurs(10, GOAL_X + 0.1, 0).placeOurs(6, -0.5, 0);
        RoleBook roles = new RoleBook(Side.WEST);
        assertThat(new GoalieSwap(0).decide(w, roles, ALL)).isNull();
        assertThat(roles.goalie()).isEqualTo(10);
    }

    @Test
    void zeroMarginSwapsOnAnyDifferenceAndMarginHoldsNearTies() {
        double d = 0.3;
        double epsilon = 0.1 * Field.ROBOT_RADIUS;
        // goalie a little farther than robot 7
        WorldModel w = new WorldModel(Side.WEST).placeOurs(10, GOAL_X + d + epsilon, 0).placeOurs(7, GOAL_X + d, 0);
        RoleBook design = new RoleBook(Side.WEST);
        assertThat(new GoalieSwap(0).decide(w, design, ALL)).isNotNull();
        RoleBook damped = new RoleBook(Side.WEST);
        assertThat(new GoalieSwap(0.5).decide(w, damped, ALL)).isNull();
        assertThat(damped.goalie()).isEqualTo(10);
    }

    @Test
    void equalDistancesDoNotSwap() {
        WorldModel w = new WorldModel(Side.WEST).placeOurs(10, GOAL_X, 0.3).placeOurs(7, GOAL_X, -0.3);
        assertThat(new GoalieSwap(0).decide(w, new RoleBook(Side.WEST), ALL)).isNull();
    }

    @Test
    void marginStopsFlappingBetweenTwoRobotsThatJitterAroundATie() {
        int flapsDesign = countSwapsWhileJittering(0);
        int flapsDamped = countSwapsWhileJittering(GoalieSwap.DEFAULT_MARGIN_RADII);
        assertThat(flapsDesign).isGreaterThan(10);
        assertThat(flapsDamped).isZero();
    }

    private static int countSwapsWhileJittering(double marginRadii) {
        GoalieSwap swap = new GoalieSwap(marginRadii);
        RoleBook roles = new RoleBook(Side.WEST);
        WorldModel w = new WorldModel(Side.WEST);
        int swaps = 0;
        for (int k = 0; k < 20; k++) {
            double jitter = (k % 2 == 0 ? 1 : -1) * 0.1 * Field.ROBOT_RADIUS;
            w.placeOurs(10, GOAL_X + 0.3 + jitter, 0).placeOurs(7, GOAL_X + 0.3 - jitter, 0);
            if (swap.decide(w, roles, ALL) != null) {
                swaps++;
            }
        }
        return swaps;
    }

    @Test
    void goalieWithoutPermitIsReplacedByNearestPermittedRobot() {
        WorldModel w = new WorldModel(Side.WEST).placeOurs(10, GOAL_X + 0.05, 0).placeOurs(8, -0.2, 0)
                .placeOurs(9, 0.5, 0);
        RoleBook roles = new RoleBook(Side.WEST);
        GoalieSwap.Swap s = new GoalieSwap(0.5).decide(w, roles, id -> id != 10);
        assertThat(s).isEqualTo(new GoalieSwap.Swap(8, 10, Strategy.DRIVE_BALL, 0));
        assertThat(roles.goalie()).isEqualTo(8);
    }

    @Test
    void eastTeamMeasuresFromTheEastGoal() {
        DecisionCycle cycle = new DecisionCycle(CoachConfig.builder().side(Side.EAST).hysteresisRadii(0).build());
        // wire coordinates (west view): 15 is east's goalie but stands mid-field, 12 is near the east goal
        Decision d = cycle.onFrame(Frames.frame().ball(0, 0).robot(15, 0.2, 0).robot(12, 1.25, 0.05).tag(1), ALL);
        assertThat(d.swap()).isEqualTo(new GoalieSwap.Swap(12, 15, Strategy.OFFSIDE, 0));
        assertThat(d.forRobot(12)).isEqualTo(new PlayerInstruction(12, Strategy.GOALIE, 0));
    }

    @Test
    void negativeOrNonFiniteMarginIsRejected() {
        assertThatThrownBy(() -> new GoalieSwap(-1)).isInstanceOf(IllegalArgumentException.class);
        assertThatThrownBy(() -> new GoalieSwap(Double.NaN)).isInstanceOf(IllegalArgumentException.class);
    }
}
