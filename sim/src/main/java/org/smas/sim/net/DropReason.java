package org.smas.sim.net;

import java.util.Locale;

/** Why an incoming robot action was not applied. */
public enum DropReason {
    /** The robot id is not a robot (not 6–15). */
    UNKNOWN_ROBOT,
    /** The robot is played in-process, not remote-controlled. */
    NOT_REMOTE,
    /** Steer or speed is NaN or infinite. */
    NON_FINITE,
    /** The operation or short code is out of range. */
    BAD_CODE,
    /** Answers a frame that was never sent (a tag from the future would block the robot's later actions). */
    UNKNOWN_FRAME,
    /** Answers an older frame than an action already received (reordered datagram). */
    STALE,
    /** A newer action of the same robot arrived before the tick could apply this one. */
    SUPERSEDED,
    /** The sender does not hold the robot's control permit ({@link ControlGuard}). */
    NOT_PERMITTED,
    /** Some other message arrived on the action port. */
    NOT_AN_ACTION;

    public String label() {
        return name().toLowerCase(Locale.ROOT);
    }

    /**
     * Whether the action lost only to a newer answer of the same robot ({@link #SUPERSEDED}: every answer but
     * the last before a tick, so all answers before kick-off; {@link #STALE}: overtaken on the way), so the robot
     * still acts on its newest answer. Every other cause refuses what a sender meant to do: worth a look.
     */
    public boolean harmless() {
        return this == SUPERSEDED || this == STALE;
    }
}
