package org.smas.rcs.behaviour;

import org.smas.geom.Field;
import org.smas.geom.Vec2;

/**
 * Offside / blocker (role 2): block their goalie, the opponent nearest their goal. Park beside it on the goal
 * line, on the side the ball is on, so it cannot shuffle across to meet a shot. Straight at the point when
 * that opponent is my nearest opponent (touching it is the point), else with avoidance. Parked there the
 * blocker is also an open pass candidate close to their goal.
 */
final class Offside {
    private static final double R = Field.ROBOT_RADIUS;
    /** Centre distance kept from the blocked goalie (just more than touching). */
    static final double BESIDE = 2.2 * R;
    /** Where to wait when no opponent is seen. */
    private static final Vec2 WAIT = new Vec2(0.9, 0);

    private final ObstacleAvoidance avoidance;

    Offside(ObstacleAvoidance avoidance) {
        this.avoidance = avoidance;
    }

    void act(WorldView w, Move out) {
        int g = w.opponentNearest(Field.EAST_GOAL);
        if (g < 0) {
            Vec2 target = w.fromMe(WAIT);
            avoidance.goTo(w, target, BallControl.arrivalSpeed(target.r()), out);
            return;
        }
        Vec2 goalie = w.opponentAbs(g);
        double side = w.ballAbs().y() >= goalie.y() ? 1 : -1;
        Vec2 spot = new Vec2(Math.min(goalie.x(), Field.HALF_LENGTH - R), goalie.y() + side * BESIDE);
        Vec2 target = BallControl.clampToField(w, w.fromMe(spot));
        double speed = BallControl.arrivalSpeed(target.r());
        if (w.opponentNearest(w.me()) == g) {
            out.set(target.t(), speed, false);
        } else {
            avoidance.goTo(w, target, speed, out);
        }
    }
}
