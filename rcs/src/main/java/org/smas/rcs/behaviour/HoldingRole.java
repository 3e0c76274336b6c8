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

    /**
     * The center's and the forward's spot: {@code aheadX} ahead of the ball (negative: behind), x kept within
     * {@code minX…maxX}, at {@code y}.
     */
    static Vec2 ahead(Vec2 ball, double aheadX, double minX, double maxX, double y) {
        return new Vec2(Math.max(minX, Math.min(maxX, ball.x() + aheadX)), y);
    }
}
