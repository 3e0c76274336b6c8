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
 *
 * <p>It also makes <em>open passes</em> ({@link #openPass}): to a teammate the §4 pattern does not match (a marker or a
 * packed defence stands in its triangles), when no opponent can come near the ball's path — each loses at least
 * {@link #OPEN_MARGIN_S} to it — the receiver stands at least {@link #OPEN_MIN_LENGTH} away and the carrier is behind
 * the ball within {@link #OPEN_LINE_UP_DEG} of the pass line.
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
    /**
     * An open pass: every opponent loses this much (s) to the ball up to the catch. Far above the §4 passes' margin,
     * because nothing else vouches for it: at 0.3 s FastBreak's forwards, waiting in our half, took 9 % of them and
     * scored from there (docs/PASSES.md, "Open passes").
     */
    static final double OPEN_MARGIN_S = 0.45;
    /**
     * Wider than the §4 passes' line-up: an uncontested pass leaves time for the passer's last turn (the RCS takes a
     * pass within 36° of its line to the ball).
     */
    static final double OPEN_LINE_UP_DEG = 20;
    /**
     * The receiver runs to meet the ball (at 0.3 against its 0.5 units/s), so a pass ends after about 5/8 of the
     * distance less a robot radius: from 0.45 it travels the 0.25 that make it a pass, not a ball handed over.
     */
    static final double OPEN_MIN_LENGTH = 0.45;
    /** No open pass to a teammate deep in our half (the goalie, a sweeper at home): a ball lost there is a goal. */
    static final double OPEN_MIN_RECEIVER_X = -0.6;
    private static final double OPEN_COS_LINE_UP = Math.cos(Math.toRadians(OPEN_LINE_UP_DEG));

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

    /** Whether the open pass from the carrier to a receiver the §4 pattern does not match should be made. */
    @Override
    public boolean openPass(WorldModel world, int carrierSlot, int receiverSlot) {
        if (world.ourX(receiverSlot) < OPEN_MIN_RECEIVER_X) {
            return false;
        }
        Rating r = rate(world, carrierSlot, receiverSlot, OPEN_COS_LINE_UP, OPEN_MIN_LENGTH);
        return r != null && r.marginS() >= OPEN_MARGIN_S;
    }

    /** The rating, or {@code null} when the pass is not on at all (geometry, no catch, no gain). */
    Rating rate(WorldModel world, int carrierSlot, int receiverSlot) {
        return rate(world, carrierSlot, receiverSlot, cosLineUp, MIN_LENGTH);
    }

    /** As {@link #rate(WorldModel, int, int)} with the given line-up (cosine) and shortest pass. */
    private static Rating rate(WorldModel world, int carrierSlot, int receiverSlot, double cosLineUp,
                               double minLength) {
        double bx = world.ballX(), by = world.ballY();
        double rx = world.ourX(receiverSlot), ry = world.ourY(receiverSlot);
        double dx = rx - bx, dy = ry - by;
        double length = Math.sqrt(dx * dx + dy * dy);
        if (bx < MIN_BALL_X || length < minLength || length > MAX_LENGTH) {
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
