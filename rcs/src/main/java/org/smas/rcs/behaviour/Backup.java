package org.smas.rcs.behaviour;

import org.smas.geom.Field;
import org.smas.geom.Vec2;

/**
 * Backup (role 1): nearest teammate to the ball → drive the ball; else hold the point 3 R behind the ball on
 * the line from their goal through the ball (between the ball and our goal), with avoidance.
 */
final class Backup extends HoldingRole {
    static final double HOLD_BEHIND = 3 * Field.ROBOT_RADIUS;

    Backup(DriveBall driveBall, ObstacleAvoidance avoidance) {
        super(driveBall, avoidance);
    }

    @Override
    Vec2 spot(Vec2 ball) {
        return ball.plus(ball.minus(Field.EAST_GOAL).withLength(HOLD_BEHIND));
    }
}
