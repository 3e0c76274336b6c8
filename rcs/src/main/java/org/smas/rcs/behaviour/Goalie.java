package org.smas.rcs.behaviour;

import org.smas.geom.Angles;
import org.smas.geom.Field;
import org.smas.geom.Vec2;

/**
 * Goalie (role 0). Ball behind me → clear it: push it away from our goal centre and kick once the kick
 * points away from the goal. Out of the goal area (more than 1.4 R from the goal centre in x or 4.25 R in y)
 * → return with avoidance. Otherwise shuffle along the goal line, pressing back against it, to stay between
 * ball and goal: towards the ball's y, or where a ball rolling at the goal will cross the line; stop when
 * level within 0.15 R, never beyond the goal width.
 */
final class Goalie {
    private static final double R = Field.ROBOT_RADIUS;
    static final double AREA_DX = 1.4 * R;
    static final double AREA_DY = 4.25 * R;
    static final double STOP = 0.15 * R;
    /** Largest |y| the goalie guards from: inside the goal width with a margin for one step of motion. */
    static final double GUARD_Y = Field.GOAL_HALF_WIDTH - 0.5 * R;
    /** x of the goal line as far back as a robot centre can go. */
    static final double LINE_X = -Field.HALF_LENGTH + R + 0.005;
    /** Backward tilt of the shuffle heading, so the goalie keeps pressing its goal line. */
    private static final double PRESS = 0.12;
    /** A clearance kick must point at least this far away from straight back at our goal. */
    private static final double CLEAR_TOLERANCE = Math.PI / 4;

    /** A ball this close to our end line (its centre's x) can only be pushed along it, not cleared from behind. */
    static final double ON_LINE_X = -Field.HALF_LENGTH + 2.5 * Field.BALL_RADIUS;

    private final BallControl ballControl;
    private final ObstacleAvoidance avoidance;
    private final boolean blocksLine;

    Goalie(BallControl ballControl, ObstacleAvoidance avoidance, TeamStyle style) {
        this.ballControl = ballControl;
        this.avoidance = avoidance;
        this.blocksLine = style.followsCoach();
    }

    void act(WorldView w, Move out) {
        Vec2 me = w.me();
        Vec2 ball = w.ballAbs();
        if (ball.x() < me.x() && !(blocksLine && onLineBesideGoal(ball))) {
            clear(w, out);
            return;
        }
        double guardY = clamp(interceptY(w), GUARD_Y);
        if (me.x() - Field.WEST_GOAL.x() > AREA_DX || Math.abs(me.y()) > AREA_DY) {
            Vec2 target = w.fromMe(new Vec2(LINE_X, guardY));
            avoidance.goTo(w, target, BallControl.arrivalSpeed(target.r()), out);
            return;
        }
        double dy = guardY - me.y();
        if (Math.abs(dy) < STOP) {
            out.hold(w);
            return;
        }
        double heading = StrictMath.atan2(Math.signum(dy), -PRESS);
        // facing the wrong way, turn on the spot first: moving while turning would carry me past the post
        out.set(heading, StrictMath.cos(Angles.difference(heading, w.heading())), false);
    }

    /**
     * A ball against our end line beside the goal mouth: no robot gets behind it to clear it, and an attacker
     * pushes it along the line into the goal (how most of FastBreak's goals were scored). The goalie keeps its
     * post instead, where the ball runs into it.
     */
    static boolean onLineBesideGoal(Vec2 ball) {
        return ball.x() < ON_LINE_X && Math.abs(ball.y()) > GUARD_Y;
    }

    /** Where to stand: level with the ball, or where a ball rolling at our goal crosses the goal line. */
    private static double interceptY(WorldView w) {
        Vec2 ball = w.ballAbs();
        Vec2 v = w.ballVelocity();
        if (v.x() < -0.05) {
            return ball.y() + v.y() * (LINE_X - ball.x()) / v.x();
        }
        return ball.y();
    }

    private void clear(WorldView w, Move out) {
        double away = w.ballAbs().minus(Field.WEST_GOAL).t();
        boolean pushing = ballControl.dribble(w, away, out);
        out.kick = pushing && BallControl.ballAtKicker(w)
                && Math.abs(Angles.normalize(w.heading() - away)) < CLEAR_TOLERANCE;
    }

    private static double clamp(double y, double limit) {
        return Math.max(-limit, Math.min(limit, y));
    }
}
