package org.smas.sim.play;

import org.smas.protocol.VisionFrame;

/**
 * The pilot of a robot commanded from outside the match: over the network live, from the log in a replay.
 * The owner sets the command before each tick; until the first one the robot stands still. A robot played by a
 * TeamBots team in its own RCS also relays its label, shown as the hosted robot's.
 */
public final class RelayedPilot implements Pilot {
    private RobotCommand command;
    private String displayString;

    public RelayedPilot(double initialHeading) {
        this.command = RobotCommand.stop(initialHeading);
    }

    public void set(RobotCommand command) {
        this.command = command;
    }

    /** The label the robot's team shows under it from now on ({@code null} or {@code ""}: none). */
    public void show(String displayString) {
        this.displayString = displayString;
    }

    @Override
    public String displayString() {
        return displayString;
    }

    public RobotCommand current() {
        return command;
    }

    @Override
    public RobotCommand decide(VisionFrame frame) {
        return command;
    }
}
