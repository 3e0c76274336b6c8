package org.smas.sim.world;

import org.smas.geom.Field;

/** The TeamBots SocSmall robot: a kinematic disc with a kicker at its front (DESIGN.md §3.3). */
public final class SocSmall {
    /** Body radius (DESIGN.md §3: robot radius 0.06). */
    public static final double RADIUS = Field.ROBOT_RADIUS;
    /** Top speed in m/s at speed fraction 1 (DESIGN.md §3.3: top speed 0.30 m/s). */
    public static final double TOP_SPEED = 0.30;
    /** Turn rate in rad/s; a step turns at most this × dt (DESIGN.md §3.3: turn rate 2π rad/s). */
    public static final double TURN_RATE = 2 * Math.PI;
    /** Ball speed a kick sets, m/s (DESIGN.md §3.3: kick speed 0.50 m/s). */
    public static final double KICK_SPEED = 0.50;
    /** Distance of the kick spot ahead of the centre (DESIGN.md §3.3: the kick spot is 0.06 ahead of the centre). */
    public static final double KICK_SPOT_OFFSET = 0.06;
    /** The ball centre must be this close to the kick spot for a kick (DESIGN.md §3.3: kick-spot radius 0.02). */
    public static final double KICK_SPOT_RADIUS = 0.02;
    /**
     * Closest a robot centre may come to any obstacle surface: another robot's rim or a corner circle
     * (DESIGN.md §3.3: closer than 0.06 to any obstacle surface, centre distance < 0.12 for two robots).
     */
    public static final double CLEARANCE = RADIUS;

    private SocSmall() {
    }
}
