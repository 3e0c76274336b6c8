package org.smas.rcs.behaviour;

import org.smas.geom.BallPhysics;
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
        // plain numbers in the loop: it runs every frame of a catch, and only the answer needs a vector
        for (double s = STEP; s < stop; s += STEP) {
            double px = ball.x() + u.x() * s, py = ball.y() + u.y() * s;
            double mine = BallPhysics.touchSeconds(StrictMath.hypot(me.x() - px, me.y() - py));
            if (mine + SLACK_S <= BallPhysics.ballTime(s, speed)) {
                return new Vec2(px, py);
            }
        }
        return ball.plus(u.times(stop));
    }
}
