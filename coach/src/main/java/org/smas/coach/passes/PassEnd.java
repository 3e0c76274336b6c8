package org.smas.coach.passes;

import java.util.Locale;

/**
 * Why the coach closed a pass it planned. "Kicked" is the coach's own reading of the frames: the ball moving faster
 * than a kick ({@code BallTrack.KICKED_SPEED}), whoever kicked it; the simulator's pass count (a pass kick by the
 * passer, labelled {@code PS}) is the true one. Counted per match in the coach's report ({@code pass_ends}), so that
 * a planned pass never kicked says why.
 */
public enum PassEnd {
    /** The receiver has the ball, after a kick. */
    RECEIVED,
    /** The receiver came to the ball before any kick (the passer dribbled up to it, or it ran in). */
    MET_UNKICKED,
    /** The ball rolls and can no longer reach the receiver first: called off. */
    CALLED_OFF,
    /** Before the kick, an opponent got nearer the ball than any of ours. */
    CONTROL_LOST,
    /** Neither received nor called off within the pass time-out. */
    TIMED_OUT,
    /** The passer or the receiver lost its permit. */
    PERMIT_LOST,
    /** A goalie swap took the passer or the receiver, or the game stopped. */
    INTERRUPTED;

    /** The report's key: the name in lower case. */
    public String key() {
        return name().toLowerCase(Locale.ROOT);
    }
}
