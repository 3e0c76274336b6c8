package org.smas.coach.roles;

import java.util.function.IntPredicate;
import org.smas.coach.world.WorldModel;
import org.smas.geom.BallPhysics;
import org.smas.geom.Field;
import org.smas.protocol.ObjectIds;

/**
 * Passive goalie assignment (DESIGN.md §4 step 2): the teammate nearest the centre of our goal should be the
 * goalie. When it is not, it swaps standing roles with the current goalie: the new goalie becomes goalie
 * of area 0, the old goalie takes the role the new one had.
 *
 * <p>The design swaps as soon as the goalie's distance D<sub>g</sub> exceeds the nearest teammate's
 * D<sub>n</sub>. Two robots at nearly equal distance would then swap back and forth, so a hysteresis
 * margin is added: swap only when D<sub>g</sub> &gt; D<sub>n</sub> + margin. A margin of 0 is exactly the
 * design. A goalie that is not eligible (no live permit) or not seen counts as infinitely far.
 */
public final class GoalieSwap {

    /** When a swap may happen. */
    public enum Rule {
        /** The design: whenever a teammate is nearer our goal centre (plus the hysteresis margin). */
        DESIGN,
        /**
         * The design's choice, made only when it is needed and safe: while the ball is out of our defending zone
         * (x &ge; {@link #DEFENDING_ZONE_X}, team-relative), when the goalie could not get back to our goal centre
         * before a ball kicked now could, and the new goalie could (see {@link #handOverHelps}).
         */
        SAFE,
        /** Never: the initial goalie keeps the goal. */
        OFF;

        /** The rule a coach uses unless told otherwise. */
        public static final Rule DEFAULT = SAFE;

        public static Rule parse(String s) {
            return switch (s.toLowerCase(java.util.Locale.ROOT)) {
                case "design" -> DESIGN;
                case "safe" -> SAFE;
                case "off" -> OFF;
                default -> throw new IllegalArgumentException(
                        "goalie swap must be design, safe or off, not '" + s + "'");
            };
        }
    }

    /** Seconds the new goalie needs beyond its run (turning, settling). */
    static final double SETTLE_S = 0.5;

    /**
     * No hand-over while the ball is deeper than this in our half (team-relative x). There the robot nearest our goal
     * centre is nearly always the ball driver, chasing the ball into our goal mouth; making it goalie takes our
     * ball-winner off the ball in a scramble at our goal, and the old goalie, now the driver, starts from behind
     * it. Measured (seeds 1001–1100, 10 min): such swaps cost about 0.15 goals each.
     */
    static final double DEFENDING_ZONE_X = -0.5;

    /** Default margin: half a robot radius. */
    public static final double DEFAULT_MARGIN_RADII = 0.5;

    /**
     * One swap: {@code newGoalie} is now goalie, {@code oldGoalie} took {@code oldGoalieRole}/{@code oldGoalieObject}.
     */
    public record Swap(int newGoalie, int oldGoalie, int oldGoalieRole, int oldGoalieObject) {
    }

    private final double margin;
    private final Rule rule;

    /** @param marginRadii hysteresis margin in robot radii, ≥ 0 */
    GoalieSwap(double marginRadii) {
        this(marginRadii, Rule.DESIGN);
    }

    /** @param marginRadii hysteresis margin in robot radii, ≥ 0 */
    public GoalieSwap(double marginRadii, Rule rule) {
        this.rule = java.util.Objects.requireNonNull(rule, "rule");
        if (!(marginRadii >= 0) || Double.isInfinite(marginRadii)) {
            throw new IllegalArgumentException("hysteresis margin must be a finite number ≥ 0, got " + marginRadii);
        }
        this.margin = marginRadii * Field.ROBOT_RADIUS;
    }

    /**
     * Whether a robot {@code goalD} from our goal centre guards it in time: it gets there, at robot speed and with
     * {@link #SETTLE_S}, before a ball kicked now from where the ball is could (at the kick speed, which it only
     * loses). Needs a known ball.
     */
    static boolean guardsInTime(WorldModel world, double goalD) {
        return guardsInTime(goalD, kickToGoalS(world));
    }

    private static boolean guardsInTime(double goalD, double kickToGoalS) {
        return goalD / BallPhysics.ROBOT_SPEED + SETTLE_S < kickToGoalS;
    }

    /** Seconds a ball kicked now from where it is needs, at least, to reach our goal centre. */
    private static double kickToGoalS(WorldModel world) {
        return Math.hypot(world.ballX() + Field.HALF_LENGTH, world.ballY()) / BallPhysics.KICK_SPEED;
    }

    /**
     * The safe rule's test. The new goalie must guard in time, so the goal stays guarded through the hand-over, and
     * the old one must not: a goalie that gets back in time keeps the goal. Without that second test nearly every
     * swap was of a goalie a few steps out of place when the ball went back to the centre spot: it changed nothing
     * for the goal but sent the new goalie's role to a robot further from its spot (seeds 9001–9400: 292 swaps in
     * 400 matches; 25 are left). A ball in our defending zone never allows a swap (see {@link #DEFENDING_ZONE_X}).
     */
    static boolean handOverHelps(WorldModel world, double newGoalieD, double oldGoalieD) {
        if (!world.ballKnown() || world.ballX() < DEFENDING_ZONE_X) {
            return false;
        }
        double ballS = kickToGoalS(world);
        return guardsInTime(newGoalieD, ballS) && !guardsInTime(oldGoalieD, ballS);
    }

    /**
     * Checks this frame and, when a swap is due, makes it in {@code roles}.
     *
     * @param eligible which of our robot ids may be goalie (e.g. those with a live permit)
     * @return the swap made, or {@code null}
     */
    public Swap decide(WorldModel world, RoleBook roles, IntPredicate eligible) {
        int goalie = roles.goalie();
        if (goalie < 0 || rule == Rule.OFF) {
            return null;
        }
        int nearest = -1;
        double nearestD = Double.POSITIVE_INFINITY;
        for (int s = 0; s < ObjectIds.TEAM_SIZE; s++) {
            int id = world.ourId(s);
            if (world.ourKnown(s) && eligible.test(id)) {
                double d = world.ourDistanceToOwnGoal(s);
                if (d < nearestD) {
                    nearestD = d;
                    nearest = id;
                }
            }
        }
        if (nearest < 0 || nearest == goalie) {
            return null;
        }
        int gs = world.ourSlot(goalie);
        double goalieD = world.ourKnown(gs) && eligible.test(goalie)
                ? world.ourDistanceToOwnGoal(gs) : Double.POSITIVE_INFINITY;
        if (!(goalieD > nearestD + margin)) {
            return null;
        }
        if (rule == Rule.SAFE && !handOverHelps(world, nearestD, goalieD)) {
            return null;
        }
        int takenRole = roles.role(nearest);
        int takenObject = roles.object(nearest);
        roles.swap(nearest, goalie);
        return new Swap(nearest, goalie, takenRole, takenObject);
    }
}
