package org.smas.rcs.behaviour;

import org.smas.geom.Vec2;

/**
 * A positional role (backup, center, sweeper, forward): the teammate nearest the ball drives it; everyone else holds
 * the role's spot, reached with avoidance and slowing on arrival. Only where the spot is differs between the roles.
 */
abstract class HoldingRole {
    private final DriveBall driveBall;
    private final ObstacleAvoidance avoidance;

    HoldingRole(DriveBall driveBall, ObstacleAvoidance avoidance) {
        this.driveBall = driveBall;
        this.avoidance = avoidance;
    }

    final void act(WorldView w, Move out) {
        if (w.nearestTeammateToBall()) {
            driveBall.act(w, out);
            return;
        }
        Vec2 target = BallControl.clampToField(w, w.fromMe(spot(w.ballAbs())));
        avoidance.goTo(w, target, BallControl.arrivalSpeed(target.r()), out);
    }

    /** Where to wait for a ball at {@code ball} (team-relative, absolute). */
    abstract Vec2 spot(Vec2 ball);
}
