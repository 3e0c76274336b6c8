package org.smas.sim.play;

import org.smas.protocol.VisionFrame;

/**
 * The pilot of a robot commanded from outside the match: over the network live, from the log in a replay.
 * The owner sets the command before each tick; until the first one the robot stands still.
 */
public final class RelayedPilot implements Pilot {
    private RobotCommand command;

    public RelayedPilot(double initialHeading) {
        this.command = RobotCommand.stop(initialHeading);
    }

    public void set(RobotCommand command) {
        this.command = command;
    }

    public RobotCommand current() {
        return command;
    }

    @Override
    public RobotCommand decide(VisionFrame frame) {
        return command;
    }
}
