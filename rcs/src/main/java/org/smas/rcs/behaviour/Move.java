package org.smas.rcs.behaviour;

/**
 * The mutable output a behaviour fills in for one frame, in the team frame (the frame in which we attack +x).
 * One per brain, reused every frame.
 */
final class Move {
    /** Heading, radians, team frame. */
    double heading;
    /** Fraction of top speed, 0..1. */
    double speed;
    boolean kick;

    void set(double heading, double speed, boolean kick) {
        this.heading = heading;
        this.speed = speed < 0 ? 0 : Math.min(speed, 1);
        this.kick = kick;
    }

    /** Stand still, keeping the current heading. */
    void hold(WorldView w) {
        set(w.heading(), 0, false);
    }
}
