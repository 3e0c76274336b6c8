package org.smas.rcs.hosted;

import org.smas.protocol.VisionFrame;
import org.smas.rcs.behaviour.Command;

/**
 * Robots of a team written outside SMAS (a TeamBots team), played in this JVM: one side's five robots in the
 * simulator, or the one robot of an RCS. Called from one thread, on the frames of the running game only.
 */
public interface HostedRobots {

    /** Robot {@code robotId}'s command for {@code frame}; {@code null} keeps its previous command. */
    Command decide(int robotId, VisionFrame frame);

    /**
     * The label robot {@code robotId}'s team shows under it as of its last decision (TeamBots'
     * {@code setDisplayString}), cleaned as the simulator shows it; {@code null} or {@code ""} for none.
     */
    default String displayString(int robotId) {
        return null;
    }

    /** How many of the team's calls threw (each robot keeps its last command when its step does). */
    default long failures() {
        return 0;
    }

    /** The final whistle: the team's end-of-trial calls, once; releases what the team was loaded from. */
    void finish();
}
