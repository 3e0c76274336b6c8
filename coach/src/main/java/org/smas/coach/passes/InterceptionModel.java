package org.smas.coach.passes;

import org.smas.coach.world.WorldModel;
import org.smas.geom.BallPhysics;
import org.smas.geom.Field;
import org.smas.protocol.ObjectIds;

/**
 * Who gets to a kicked ball first (team-relative coordinates, we attack +x): the ball leaves at the kick speed
 * after a kick delay and slows at the rolling deceleration; every robot runs straight at top speed to a point of
 * its path after a reaction delay. Passes ({@link PassRating}) and support spots ({@link SupportPlanner}) are
 * rated with the same model, so a spot the coach picks is one it will later pass to.
 *
 * <p>Ideas, not code, from small-size league practice (CMUnited's interception times, Sumatra's pass target
 * raters): a pass is as safe as the smallest time an opponent loses to the ball over its path.
 */
final class InterceptionModel {
    /** From the coach's decision to the kick: the instruction's frame, lining up, the kick's frame. */
    static final double KICK_DELAY_S = 0.15;
    /** Everyone else sees the kick a frame or two late. */
    static final double REACTION_S = 0.05;
    /** The ball must stay this far inside the walls until the catch. */
    static final double WALL_CLEARANCE = 0.03;
    private static final double STEP = 0.02;

    /**
     * The outcome of a kick along a path: {@code marginS} is the smallest time (s) any opponent loses to the ball
     * at any point up to the catch; {@code catchS} is how far the ball rolls until the receiver touches it.
     */
    record Lane(double marginS, double catchX, double catchY, double catchS) {
    }

    private InterceptionModel() {
    }

    /**
     * A kick from (bx, by) towards (tx, ty) for a receiver starting at (rx, ry); {@code carrierSlot} and
     * {@code receiverSlot} (−1 for none) are ours that do not count as spoiling the pass. Returns {@code null}
     * when the receiver cannot get there, the ball leaves the field first or another teammate would take it.
     */
    static Lane lane(WorldModel world, double bx, double by, double tx, double ty, double rx, double ry,
                     int carrierSlot, int receiverSlot, double kickDelayS) {
        return lane(world, bx, by, tx, ty, rx, ry, carrierSlot, receiverSlot, kickDelayS, BallPhysics.KICK_SPEED);
    }

    /** As above for a ball that leaves at {@code speed} (a ball already rolling: delay 0, its current speed). */
    static Lane lane(WorldModel world, double bx, double by, double tx, double ty, double rx, double ry,
                     int carrierSlot, int receiverSlot, double kickDelayS, double speed) {
        double dx = tx - bx, dy = ty - by;
        double length = Math.sqrt(dx * dx + dy * dy);
        if (length < 1e-9) {
            return null;
        }
        double ux = dx / length, uy = dy / length;
        double margin = Double.POSITIVE_INFINITY;
        double maxS = Math.min(length + 0.3, BallPhysics.stopDistance(speed) - 0.01);
        for (double s = STEP; s <= maxS; s += STEP) {
            double px = bx + s * ux, py = by + s * uy;
            if (Math.abs(px) > Field.HALF_LENGTH - WALL_CLEARANCE || Math.abs(py) > Field.HALF_WIDTH - WALL_CLEARANCE) {
                return null;
            }
            double tb = kickDelayS + BallPhysics.ballTime(s, speed);
            for (int o = 0; o < ObjectIds.TEAM_SIZE; o++) {
                if (world.theirKnown(o)) {
                    margin = Math.min(margin, reachTime(world.theirX(o), world.theirY(o), px, py) - tb);
                }
                if (o != carrierSlot && o != receiverSlot && world.ourKnown(o)
                        && reachTime(world.ourX(o), world.ourY(o), px, py) < tb) {
                    return null;
                }
            }
            if (reachTime(rx, ry, px, py) <= tb) {
                return new Lane(margin, px, py, s);
            }
        }
        return null;
    }

    /** Seconds a robot at (x, y) needs to touch a ball at (px, py), counted from the kick. */
    static double reachTime(double x, double y, double px, double py) {
        double dx = px - x, dy = py - y;
        return REACTION_S + BallPhysics.touchSeconds(Math.sqrt(dx * dx + dy * dy));
    }
}
