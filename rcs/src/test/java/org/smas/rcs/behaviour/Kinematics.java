package org.smas.rcs.behaviour;

import org.smas.geom.Angles;

/**
 * A single robot moved by the simulator's kinematic rules (turn at most 2π·dt towards the heading, then move
 * along the new heading at speed × 0.30; the walls stop motion), to check what commands do over time.
 */
final class Kinematics {
    static final double DT = 0.025;
    static final double TOP_SPEED = 0.30;
    private static final double MAX_X = 1.31;
    private static final double MAX_Y = 0.7025;

    double x;
    double y;
    double heading;

    Kinematics(double x, double y, double heading) {
        this.x = x;
        this.y = y;
        this.heading = heading;
    }

    void step(Command c) {
        double turn = Angles.difference(c.heading(), heading);
        double max = Angles.TWO_PI * DT;
        heading = Angles.normalize(heading + Math.max(-max, Math.min(max, turn)));
        double nx = x + StrictMath.cos(heading) * c.speed() * TOP_SPEED * DT;
        double ny = y + StrictMath.sin(heading) * c.speed() * TOP_SPEED * DT;
        if (Math.abs(nx) <= MAX_X) {
            x = nx;
        }
        if (Math.abs(ny) <= MAX_Y) {
            y = ny;
        }
    }
}
