package org.smas.sim.world;

import org.smas.geom.Field;

/** The TeamBots SocSmall robot: a kinematic disc with a kicker at its front (ref/teambots/FACTS.md, "Robot"). */
public final class SocSmall {
    /** Body radius (FACTS "Robot radius 0.06"). */
    public static final double RADIUS = Field.ROBOT_RADIUS;
    /** Top speed in m/s at speed fraction 1 (FACTS "Top speed 0.30 m/s"). */
    public static final double TOP_SPEED = 0.30;
    /** Turn rate in rad/s; a step turns at most this × dt (FACTS "turn rate 2π rad/s"). */
    public static final double TURN_RATE = 2 * Math.PI;
    /** Ball speed a kick sets, m/s (FACTS "kick speed 0.50 m/s"). */
    public static final double KICK_SPEED = 0.50;
    /** Distance of the kick spot ahead of the centre (FACTS "kick spot = centre + 0.06 along the heading"). */
    public static final double KICK_SPOT_OFFSET = 0.06;
    /** The ball centre must be this close to the kick spot for a kick (FACTS "kick-spot radius 0.02"). */
    public static final double KICK_SPOT_RADIUS = 0.02;
    /**
     * Closest a robot centre may come to any obstacle surface: another robot's rim or a corner circle
     * (FACTS "closer than 0.06 to any obstacle surface (centre distance < 0.12 for two robots)").
     */
    public static final double CLEARANCE = RADIUS;

    private SocSmall() {
    }
}
