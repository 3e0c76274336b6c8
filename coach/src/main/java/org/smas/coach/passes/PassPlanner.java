package org.smas.coach.passes;

import java.util.function.IntPredicate;
import org.smas.coach.world.WorldModel;
import org.smas.geom.Field;
import org.smas.protocol.ObjectIds;

/**
 * Pass pattern matching (DESIGN.md §4 step 3), in team-relative coordinates (we attack +x):
 * <ol>
 *   <li>only when we control the ball; the carrier is our robot nearest the ball;</li>
 *   <li>candidates are the other teammates ahead of the ball (x &gt; ball.x), taken in id order;</li>
 *   <li>the first candidate with a <em>good position</em> — no opponent in the triangle (candidate, their
 *       upper post, their lower post) — and a <em>clear passing area</em> — no opponent in the triangle
 *       (ball, candidate, P) — is the receiver.</li>
 * </ol>
 * P is a post of their goal: when the candidate is outside the triangle (ball, upper post, lower post), P is
 * the upper post if the candidate is above the ball (y &gt; ball.y), else the lower post; when inside, the
 * other way round. Triangles use {@link PointInTriangle} (closed; degenerate ones hold nothing).
 * The policy's {@link PassRater} says which matches are worth it: the first candidate that matches <em>and</em> is
 * worth the risk is taken; under {@link PassPolicy#SMART} and {@link PassPolicy#RATED} their keeper standing in its
 * goal area is not counted in the triangles. When no candidate matches, the first teammate the rater takes an
 * <em>open pass</em> to ({@link PassRater#openPass}, none under the design's rule) is the receiver.
 */
public final class PassPlanner {

    /** A planned pass from {@code passer} to {@code receiver} (wire ids). */
    public record PassPlan(int passer, int receiver) {
    }

    private static final double GOAL_X = Field.HALF_LENGTH;
    private static final double UPPER_Y = Field.GOAL_HALF_WIDTH;
    private static final double LOWER_Y = -Field.GOAL_HALF_WIDTH;

    /** Depth and extra half-width (beyond the posts) of the area where their keeper is exempt. */
    static final double KEEPER_DEPTH = 0.2;
    static final double KEEPER_WIDTH = 0.1;

    private final PassRater rater;
    /**
     * Under the rated and smart policies, their keeper in its goal area does not spoil the §4 triangles: it stands
     * in nearly every one of them, so the pure rule finds almost no receiver in a match; the interception model
     * still counts it when it rates the pass.
     */
    private final boolean keeperExempt;

    /** The pure §4 pattern match. */
    PassPlanner() {
        this(new DesignPass());
    }

    /** The planner {@code rules} ask for: their policy's rater, with their margin and line-up. */
    public PassPlanner(PassRules rules) {
        this(rules.policy().rater(rules));
    }

    /** A match is planned only when {@code rater} finds it worthwhile. */
    PassPlanner(PassRater rater) {
        this.rater = java.util.Objects.requireNonNull(rater, "rater");
        this.keeperExempt = rater.exemptsKeeper();
    }

    /**
     * @param eligible which of our robot ids may take part (e.g. those with a live permit)
     * @return the pass to make, or {@code null}
     */
    public PassPlan plan(WorldModel world, IntPredicate eligible) {
        if (!world.weControlBall()) {
            return null;
        }
        int carrierSlot = world.ourNearestToBall();
        int carrier = world.ourId(carrierSlot);
        if (!eligible.test(carrier)) {
            return null;
        }
        double bx = world.ballX(), by = world.ballY();
        for (int s = 0; s < ObjectIds.TEAM_SIZE; s++) {
            int id = world.ourId(s);
            if (s == carrierSlot || !world.ourKnown(s) || !eligible.test(id)) {
                continue;
            }
            double cx = world.ourX(s), cy = world.ourY(s);
            if (cx > bx && goodPosition(world, cx, cy, keeperExempt)
                    && clearPassingArea(world, bx, by, cx, cy, keeperExempt)
                    && rater.worthwhile(world, carrierSlot, s)) {
                return new PassPlan(carrier, id);
            }
        }
        for (int s = 0; s < ObjectIds.TEAM_SIZE; s++) {
            int id = world.ourId(s);
            if (s != carrierSlot && world.ourKnown(s) && eligible.test(id) && rater.openPass(world, carrierSlot, s)) {
                return new PassPlan(carrier, id);
            }
        }
        return null;
    }

    /** No opponent inside the triangle (candidate, their upper post, their lower post). */
    static boolean goodPosition(WorldModel world, double cx, double cy) {
        return goodPosition(world, cx, cy, false);
    }

    /** As {@link #goodPosition(WorldModel, double, double)}, optionally not counting a keeper in its goal area. */
    static boolean goodPosition(WorldModel world, double cx, double cy, boolean keeperExempt) {
        return !anyOpponentIn(world, cx, cy, GOAL_X, UPPER_Y, GOAL_X, LOWER_Y, keeperExempt);
    }

    /** No opponent inside the triangle (ball, candidate, P), P chosen by the design's rule. */
    static boolean clearPassingArea(WorldModel world, double bx, double by, double cx, double cy) {
        return clearPassingArea(world, bx, by, cx, cy, false);
    }

    static boolean clearPassingArea(WorldModel world, double bx, double by, double cx, double cy,
                                    boolean keeperExempt) {
        double py = passPostY(bx, by, cx, cy);
        return !anyOpponentIn(world, bx, by, cx, cy, GOAL_X, py, keeperExempt);
    }

    /** The y of post P (at x = their goal line) for a pass from the ball to a candidate. */
    static double passPostY(double bx, double by, double cx, double cy) {
        boolean inside = PointInTriangle.contains(bx, by, GOAL_X, UPPER_Y, GOAL_X, LOWER_Y, cx, cy);
        boolean above = cy > by;
        return above != inside ? UPPER_Y : LOWER_Y;
    }

    /** Their goal area, where their keeper stands (it is inside nearly every good-position triangle). */
    static boolean inTheirGoalArea(double x, double y) {
        return x > GOAL_X - KEEPER_DEPTH && Math.abs(y) < UPPER_Y + KEEPER_WIDTH;
    }

    private static boolean anyOpponentIn(WorldModel world, double ax, double ay, double bx, double by,
                                         double cx, double cy, boolean keeperExempt) {
        for (int s = 0; s < ObjectIds.TEAM_SIZE; s++) {
            if (world.theirKnown(s) && !(keeperExempt && inTheirGoalArea(world.theirX(s), world.theirY(s)))
                    && PointInTriangle.contains(ax, ay, bx, by, cx, cy, world.theirX(s), world.theirY(s))) {
                return true;
            }
        }
        return false;
    }
}
