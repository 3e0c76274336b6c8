package org.smas.coach.passes;

import org.smas.coach.world.WorldModel;
import org.smas.geom.Field;

/**
 * Rates a pass the §4 pattern allows with a physical model of the ball and the robots (team-relative
 * coordinates, we attack +x). The kicked ball leaves at the kick speed and slows at the rolling deceleration;
 * every robot runs at top speed to each point of its path after a reaction delay; the receiver moves to meet
 * it. The pass is <em>on</em> when the receiver can reach the ball's path at some point before any opponent
 * (and before any other teammate) can reach any point up to there, with a safety margin, the ball stays on the
 * field until then, and the catch gains ground over where the ball is now ({@link InterceptionModel}).
 */
final class PassRating implements PassRater {
    static final double MIN_LENGTH = 0.25;
    static final double MAX_LENGTH = 1.0;
    /** The catch must be this much nearer their goal than the ball is. */
    static final double MIN_GAIN = 0.1;
    /** No pass from behind this x: a lost ball deep in our half is a goal against. */
    static final double MIN_BALL_X = -0.7;
    /** Within this of their goal centre the carrier shoots (the robots' shooting range). */
    static final double SHOOT_RANGE = 1.0;
    /** The carrier must be this close to the ball (centre distance) to kick soon. */
    static final double CARRIER_REACH = 4 * Field.ROBOT_RADIUS;

    /** The rating: the smallest time (s) an opponent loses to the ball before the catch, and where it is caught. */
    record Rating(double marginS, double catchX, double catchY, double catchS) {
    }

    /** Seconds every opponent must lose to the ball at every point before the catch ({@link PassRules#marginS}). */
    private final double marginS;
    /**
     * Cosine of the largest angle between carrier→ball and ball→receiver ({@link PassRules#lineUpDeg}): the carrier is
     * already behind the ball on the pass line and kicks within a few frames. A carrier that must walk round the ball
     * first stops driving it, and the opponents close in meanwhile (with 36° half the planned passes were never
     * kicked).
     */
    private final double cosLineUp;

    PassRating() {
        this(PassRules.DEFAULT_MARGIN_S, PassRules.DEFAULT_LINE_UP_DEG);
    }

    PassRating(double marginS, double lineUpDeg) {
        this.marginS = marginS;
        this.cosLineUp = Math.cos(Math.toRadians(lineUpDeg));
    }

    /** Their keeper in its goal area does not spoil the triangles; the interception model still counts it. */
    @Override
    public boolean exemptsKeeper() {
        return true;
    }

    /** Whether the pass from the carrier to the receiver should be made. */
    @Override
    public boolean worthwhile(WorldModel world, int carrierSlot, int receiverSlot) {
        Rating r = rate(world, carrierSlot, receiverSlot);
        return r != null && r.marginS() >= marginS;
    }

    /** The rating, or {@code null} when the pass is not on at all (geometry, no catch, no gain). */
    Rating rate(WorldModel world, int carrierSlot, int receiverSlot) {
        double bx = world.ballX(), by = world.ballY();
        double rx = world.ourX(receiverSlot), ry = world.ourY(receiverSlot);
        double dx = rx - bx, dy = ry - by;
        double length = Math.sqrt(dx * dx + dy * dy);
        if (bx < MIN_BALL_X || length < MIN_LENGTH || length > MAX_LENGTH) {
            return null;
        }
        double ballToGoal = Math.hypot(Field.HALF_LENGTH - bx, by);
        if (ballToGoal < SHOOT_RANGE) {
            return null;
        }
        double ux = dx / length, uy = dy / length;
        double cx = world.ourX(carrierSlot), cy = world.ourY(carrierSlot);
        double ax = bx - cx, ay = by - cy;
        double reach = Math.sqrt(ax * ax + ay * ay);
        if (reach > CARRIER_REACH || (ax * ux + ay * uy) < cosLineUp * reach) {
            return null;
        }
        InterceptionModel.Lane lane = InterceptionModel.lane(world, bx, by, rx, ry, rx, ry, carrierSlot, receiverSlot,
                InterceptionModel.KICK_DELAY_S);
        if (lane == null) {
            return null;
        }
        double gain = ballToGoal - Math.hypot(Field.HALF_LENGTH - lane.catchX(), lane.catchY());
        return gain < MIN_GAIN ? null : new Rating(lane.marginS(), lane.catchX(), lane.catchY(), lane.catchS());
    }
}
