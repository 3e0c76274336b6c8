package org.smas.rcs;

import org.smas.protocol.CoachInstruction;
import org.smas.protocol.CoordinationMode;
import org.smas.protocol.VisionFrame;

/**
 * Who plays an RCS's robot: our coached brain ({@link CoachedPlayer}) or a hosted team's ({@link HostedPlayer},
 * {@code smas rcs --brain teambots:CLASS}). It takes the decider's events one at a time, from one thread, and
 * decides which frames get an action and what the action is.
 *
 * <p>The coach's answer timing (a frame held for the coach's answer, its deadline, the coach link, a new session)
 * matters only to a player that waits for answers; the defaults are those of one that never does.
 */
interface RobotPlayer {

    /** The coach granted (or re-granted) the permit for {@code robotId}, in {@code mode}. */
    void onPermit(int robotId, CoordinationMode mode);

    /**
     * A vision frame.
     *
     * @param newerQueued a newer frame already waits behind this one
     */
    void onFrame(VisionFrame frame, boolean newerQueued);

    void onInstruction(CoachInstruction instruction);

    /** The robot played, or 0 before the permit. */
    int robotId();

    /** The simulator restarted: its frame numbers start again. */
    default void onNewSession() {
    }

    default void onCoachConnected(boolean connected) {
    }

    /** Whether a frame waits for the coach's answer. */
    default boolean waiting() {
        return false;
    }

    /** Nanos until the held frame's answer deadline; meaningful while {@link #waiting()}. */
    default long nanosToDeadline() {
        return Long.MAX_VALUE;
    }

    /** The answer deadline may have passed. */
    default void onDeadline() {
    }
}
