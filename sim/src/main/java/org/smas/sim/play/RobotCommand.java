package org.smas.sim.play;

/**
 * What a robot is told to do for one tick: desired heading (radians, field coordinates), speed fraction 0..1
 * and whether to kick.
 */
public record RobotCommand(double heading, double speed, boolean kick) {

    /** Stand still, keep turning towards {@code heading}. */
    public static RobotCommand stop(double heading) {
        return new RobotCommand(heading, 0, false);
    }
}
