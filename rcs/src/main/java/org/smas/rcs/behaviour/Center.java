package org.smas.rcs.behaviour;

import org.smas.geom.Vec2;

/**
 * Center (role 6, initial role of player 4): nearest teammate to the ball → drive the ball; else wait for a
 * fast break on the far side of the ball: at the ball's y mirrored (halved), a little behind the ball but
 * never deeper than x = −0.6 nor further up than x = 0.5, with avoidance. From there a loose ball or a pass
 * across the field finds it unmarked.
 */
final class Center extends HoldingRole {
    static final double BEHIND_BALL = 0.25;
    static final double MIN_X = -0.6;
    static final double MAX_X = 0.5;

    Center(DriveBall driveBall, ObstacleAvoidance avoidance) {
        super(driveBall, avoidance);
    }

    @Override
    Vec2 spot(Vec2 ball) {
        // on the far side of the field at half the ball's y, where a pass across finds it unmarked
        return ahead(ball, -BEHIND_BALL, MIN_X, MAX_X, -0.5 * ball.y());
    }
}
