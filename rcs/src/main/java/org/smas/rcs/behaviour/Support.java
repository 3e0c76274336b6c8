package org.smas.rcs.behaviour;

import org.smas.geom.Field;
import org.smas.geom.Vec2;
import org.smas.protocol.Strategy;

/**
 * Support play ({@code SP me x y} while the team assists the ball carrier): get open at the spot the coach chose,
 * where a pass can reach me, and wait there facing the ball, ready to receive. The goalie never leaves its goal
 * for it, and whoever is our nearest to the ball plays the ball instead (the coach moves the spot next frame).
 */
final class Support {
    /** Close enough to the spot: stop running and face the ball. */
    static final double ARRIVED = 0.5 * Field.ROBOT_RADIUS;

    private final ObstacleAvoidance avoidance;

    Support(ObstacleAvoidance avoidance) {
        this.avoidance = avoidance;
    }

    /** Returns false when I should not support now (then I play on). */
    boolean act(WorldView w, Vec2 spot, int role, Move out) {
        if (role == Strategy.GOALIE || w.nearestTeammateToBall()) {
            return false;
        }
        Vec2 target = BallControl.clampToField(w, w.fromMe(spot));
        if (target.r() < ARRIVED) {
            out.set(w.ball().t(), 0, false);
        } else {
            avoidance.goTo(w, target, BallControl.arrivalSpeed(target.r()), out);
        }
        return true;
    }
}
