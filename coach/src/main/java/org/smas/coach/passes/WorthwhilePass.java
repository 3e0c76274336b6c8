package org.smas.coach.passes;

import org.smas.coach.world.WorldModel;
import org.smas.geom.BallPhysics;
import org.smas.geom.Field;
import org.smas.protocol.ObjectIds;

/**
 * Whether a pass the §4 pattern allows is worth making (team-relative coordinates, we attack +x). A kicked ball
 * starts at 0.5 units/s and slows by 0.1 units/s², so it rolls at most 1.25 units, and robots run at 0.3 units/s:
 * a slow ball is caught by whoever gets to its path first. The pass is made only when
 * <ul>
 *   <li>it gains ground: the receiver is clearly nearer their goal than the ball, the ball is not deep in our
 *       half and not already in shooting range (there the carrier shoots);</li>
 *   <li>it can be kicked now: the carrier is at the ball and behind it on the pass line;</li>
 *   <li>it is short enough to arrive with pace, and long enough to be a pass;</li>
 *   <li>nobody else gets there first: every opponent needs clearly longer to reach any point of the path than the
 *       ball, the receiver is unmarked, and the other teammates are off the path.</li>
 * </ul>
 */
final class WorthwhilePass implements PassRater {
    private static final double R = Field.ROBOT_RADIUS;
    static final double MIN_LENGTH = 0.3;
    static final double MAX_LENGTH = 0.85;
    /** The receiver must be this much nearer their goal than the ball is. */
    static final double MIN_GAIN = 0.25;
    /** No pass from behind this x (deep in our half a lost ball is a goal against). */
    static final double MIN_BALL_X = -0.5;
    /** Within this of their goal centre the carrier shoots (the robots' shooting range). */
    static final double SHOOT_RANGE = 1.0;
    /** The carrier must be this close to the ball (centre distance) to kick at once. */
    static final double CARRIER_REACH = 4 * R;
    /** Largest angle between carrier→ball and ball→receiver for a kick without walking round the ball. */
    static final double LINE_UP = Math.PI / 6;
    /** No opponent this near the receiver. */
    static final double UNMARKED = 0.35;
    /** Time margin (s) an opponent must lose to the ball at every point of the path. */
    static final double MARGIN_S = 0.6;
    /** Other teammates stay this far off the path (their touch would spoil the pass too). */
    static final double TEAMMATE_CLEARANCE = 3 * R;
    private static final int SAMPLES = 8;

    /** Their keeper in its goal area does not spoil the triangles: it stands in nearly every one of them. */
    @Override
    public boolean exemptsKeeper() {
        return true;
    }

    @Override
    public boolean worthwhile(WorldModel world, int carrierSlot, int receiverSlot) {
        double bx = world.ballX(), by = world.ballY();
        double rx = world.ourX(receiverSlot), ry = world.ourY(receiverSlot);
        double dx = rx - bx, dy = ry - by;
        double length = Math.sqrt(dx * dx + dy * dy);
        if (bx < MIN_BALL_X || length < MIN_LENGTH || length > MAX_LENGTH) {
            return false;
        }
        double ballToGoal = Math.hypot(Field.HALF_LENGTH - bx, by);
        if (ballToGoal < SHOOT_RANGE || Math.hypot(Field.HALF_LENGTH - rx, ry) > ballToGoal - MIN_GAIN) {
            return false;
        }
        double cx = world.ourX(carrierSlot), cy = world.ourY(carrierSlot);
        double ax = bx - cx, ay = by - cy;
        double reach = Math.sqrt(ax * ax + ay * ay);
        if (reach > CARRIER_REACH || (ax * dx + ay * dy) < Math.cos(LINE_UP) * reach * length) {
            return false;
        }
        for (int s = 0; s < ObjectIds.TEAM_SIZE; s++) {
            if (world.theirKnown(s)) {
                double ox = world.theirX(s), oy = world.theirY(s);
                if (Math.hypot(ox - rx, oy - ry) < UNMARKED || beatsBall(ox, oy, bx, by, dx, dy, length)) {
                    return false;
                }
            }
            if (s != carrierSlot && s != receiverSlot && world.ourKnown(s)
                    && distanceToPath(world.ourX(s), world.ourY(s), bx, by, dx, dy, length) < TEAMMATE_CLEARANCE) {
                return false;
            }
        }
        return true;
    }

    /** Whether a robot at (x, y) could touch the ball somewhere on its path before it has clearly passed. */
    private static boolean beatsBall(double x, double y, double bx, double by, double dx, double dy, double length) {
        for (int i = 1; i <= SAMPLES; i++) {
            double f = (double) i / SAMPLES;
            double px = bx + f * dx, py = by + f * dy;
            double robot = BallPhysics.touchSeconds(Math.hypot(x - px, y - py));
            if (robot < BallPhysics.ballTime(f * length) + MARGIN_S) {
                return true;
            }
        }
        return false;
    }

    private static double distanceToPath(double x, double y, double bx, double by, double dx, double dy,
                                         double length) {
        double t = Math.max(0, Math.min(1, ((x - bx) * dx + (y - by) * dy) / (length * length)));
        return Math.hypot(x - bx - t * dx, y - by - t * dy);
    }
}
