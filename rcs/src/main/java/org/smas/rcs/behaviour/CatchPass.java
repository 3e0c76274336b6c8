package org.smas.rcs.behaviour;

import org.smas.geom.Field;
import org.smas.geom.Vec2;

/**
 * Catch a pass (instruction {@code ID me 5 p}). When the order comes I predict the passer's path with the
 * same fuzzy correction the passer uses ({@link PassAngleControl}, same inputs) and move to the nearest point of
 * it (no nearer the ball than the passer's aim point), fixed for this order. Once the ball rolls my way I run to
 * the first point of its actual line I can reach before it ({@link BallInterception}), and when it is close I
 * drive into it so it sticks (dribbles) instead of bouncing off.
 */
final class CatchPass {
    private static final double R = Field.ROBOT_RADIUS;
    /** The ball counts as caught within this distance of my centre. */
    static final double CAUGHT = 1.6 * R;
    /** Ball speed above which its actual line is used instead of the prediction. */
    static final double ROLLING = 0.15;
    /** Distance at which I go straight at a ball coming at me. */
    static final double MEET = 0.25;
    /** Nearer than this to the meeting point I slow down (farther, I run at top speed). */
    static final double ARRIVED = 0.03;

    private final ObstacleAvoidance avoidance;
    private final PassAngleControl passAngle;
    /** Where the predicted path is met, fixed when the order comes: chasing a path that moves with me never ends. */
    private Vec2 meetingPoint;
    private final double shootRange;
    private boolean caught;

    CatchPass(ObstacleAvoidance avoidance, PassAngleControl passAngle, TeamStyle style) {
        this.shootRange = style.shootRange();
        this.avoidance = avoidance;
        this.passAngle = passAngle;
    }

    /** A new catch order starts. */
    void start() {
        meetingPoint = null;
        caught = false;
    }

    /** Whether the last catch ended with the ball at my feet. */
    boolean caught() {
        return caught;
    }

    /**
     * Whether the pass cannot come yet: the ball is not rolling my way, and I am out of pass range or the ball is
     * within shooting range of their goal. Then I keep playing my role (a blocker keeps blocking) until the kick
     * comes: the passer kicks within shooting range too, once the coach has planned the pass outside it.
     */
    boolean waiting(WorldView w) {
        Vec2 v = w.ballVelocity();
        boolean coming = v.r() > ROLLING && v.dot(w.me().minus(w.ballAbs())) > 0;
        return !coming && (!PassAngleControl.inRange(w.ballAbs(), w.me())
                || w.ballAbs().distance(Field.EAST_GOAL) < shootRange);
    }

    /** One frame of catching. Returns true once the catch is over: ball caught, or taken by an opponent. */
    boolean act(WorldView w, Move out) {
        Vec2 toBall = w.ball();
        if (toBall.r() < CAUGHT) {
            out.set(toBall.t(), 0.5, false);
            caught = true;
            return true;
        }
        if (w.opponentHasBall(Pass.LOST_REACH)) {
            out.hold(w);
            return true;
        }
        Vec2 ball = w.ballAbs();
        Vec2 me = w.me();
        Vec2 v = w.ballVelocity();
        Vec2 fromBall = me.minus(ball);
        if (v.r() > ROLLING && v.dot(fromBall) > 0) {
            Vec2 meeting = BallInterception.meetingPoint(me, ball, v);
            // close, with the ball coming at me (I meet it before it reaches me): drive into it
            if (toBall.r() < MEET && me.distance(meeting) < toBall.r()) {
                out.set(toBall.t(), 1, false);
                return false;
            }
            // else run at top speed to where I get ahead of it (not at a ball rolling across), slow only on arrival
            Vec2 target = BallControl.clampToField(w, w.fromMe(meeting));
            avoidance.goTo(w, target, target.r() < ARRIVED ? BallControl.arrivalSpeed(target.r()) : 1, out);
            return false;
        }
        if (meetingPoint == null) {
            Vec2 u = Vec2.polar(1, passAngle.passBearing(w, ball, me));
            double s = Math.max(PassAngleControl.AIM_FRACTION * fromBall.r(), fromBall.dot(u));
            meetingPoint = ball.plus(u.times(s));
        }
        Vec2 target = BallControl.clampToField(w, w.fromMe(meetingPoint));
        avoidance.goTo(w, target, BallControl.arrivalSpeed(target.r()), out);
        return false;
    }
}
