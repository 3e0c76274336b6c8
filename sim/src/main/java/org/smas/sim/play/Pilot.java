package org.smas.sim.play;

import org.smas.protocol.VisionFrame;

/**
 * Decides one robot's command each tick: an in-process brain, the latest command of a remote robot, or a
 * recorded command when replaying. Called on the match thread only.
 */
@FunctionalInterface
public interface Pilot {
    RobotCommand decide(VisionFrame frame);

    /**
     * The label the robot's team shows under it, as of its last decision, already cleaned
     * ({@link DisplayString#clean}: where it came in, the team's host or the action intake, so once per label);
     * {@code null} or empty for none (every pilot but a TeamBots team's). Read on the match thread after
     * {@link #decide}.
     */
    default String displayString() {
        return null;
    }
}
