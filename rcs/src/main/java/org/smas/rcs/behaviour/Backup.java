package org.smas.rcs.behaviour;

import org.smas.geom.Field;
import org.smas.geom.Vec2;

/**
 * Backup (role 1): nearest teammate to the ball → drive the ball; else hold the point 3 R behind the ball on
 * the line from their goal through the ball (between the ball and our goal), with avoidance.
 */
final class Backup {
    static final double HOLD_BEHIND = 3 * Field.ROBOT_RADIUS;

    private final DriveBall driveBall;
    private final ObstacleAvoidance avoidance;

    Backup(DriveBall driveBall, ObstacleAvoidance avoidance) {
        this.driveBall = driveBall;
        this.avoidance = avoidance;
    }

    void act(WorldView w, Move out) {
        if (w.nearestTeammateToBall()) {
            driveBall.act(w, out);
            return;
        }
        Vec2 ball = w.ballAbs();
        Vec2 hold = ball.plus(ball.minus(Field.EAST_GOAL).withLength(HOLD_BEHIND));
        Vec2 target = BallControl.clampToField(w, w.fromMe(hold));
        avoidance.goTo(w, target, BallControl.arrivalSpeed(target.r()), out);
    }
}
