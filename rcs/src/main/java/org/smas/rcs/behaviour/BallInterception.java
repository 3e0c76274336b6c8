package org.smas.rcs.behaviour;

import org.smas.geom.BallPhysics;
import org.smas.geom.Field;
import org.smas.geom.Vec2;

/**
 * Where a receiver meets a rolling ball: the first point of the ball's line that it reaches, running straight at
 * top speed, {@link #SLACK_S} before the ball (CMUnited's interception idea: meet the ball as early as you can,
 * not where its line passes nearest). The ball slows at the rolling deceleration; a ball nobody can get ahead of
 * is met where it stops. Field coordinates.
 */
final class BallInterception {
    /** I want to be there this long before the ball: a frame of delay, turning, a ball a little off its line. */
    static final double SLACK_S = 0.1;
    private static final double STEP = 0.02;

    private BallInterception() {
    }

    /** The meeting point for a robot at {@code me} and a ball at {@code ball} moving with {@code velocity}. */
    static Vec2 meetingPoint(Vec2 me, Vec2 ball, Vec2 velocity) {
        double speed = velocity.r();
        Vec2 u = velocity.unit();
        double stop = BallPhysics.stopDistance(speed);
        for (double s = STEP; s < stop; s += STEP) {
            Vec2 p = ball.plus(u.times(s));
            double mine = Math.max(0, me.distance(p) - Field.ROBOT_RADIUS - Field.BALL_RADIUS) / BallPhysics.ROBOT_SPEED;
            if (mine + SLACK_S <= BallPhysics.ballTime(s, speed)) {
                return p;
            }
        }
        return ball.plus(u.times(stop));
    }
}
