package org.smas.sim;

import java.nio.file.Path;
import org.smas.sim.play.MatchSetup;

/**
 * How an engine runs its match.
 *
 * @param setup              the match
 * @param clock              tick pacing
 * @param failsafeMillis     a remote robot whose actions stop for longer stops moving
 * @param lockstepTimeoutMs  lockstep: longest wait for the remote robots' answers to a frame; 0 = no wait, for
 *                           links that deliver every answer before the frame's publish returns (or never)
 * @param autoStart          start by itself once {@code startWhen} remote robots have subscribed to vision
 * @param startWhen          remote robots that must have subscribed before an automatic start
 * @param fclDir             fuzzy rule directory of the built-in teams, or {@code null} for the bundled rules
 */
public record EngineSettings(MatchSetup setup, ClockMode clock, long failsafeMillis, long lockstepTimeoutMs,
                             boolean autoStart, int startWhen, Path fclDir) {

    public static final long DEFAULT_FAILSAFE_MS = 250;
    public static final long DEFAULT_LOCKSTEP_TIMEOUT_MS = 100;

    public EngineSettings {
        if (failsafeMillis <= 0) {
            throw new IllegalArgumentException("failsafe time must be positive, got " + failsafeMillis + " ms");
        }
        if (lockstepTimeoutMs < 0) {
            throw new IllegalArgumentException("lockstep timeout must be 0 or more, got " + lockstepTimeoutMs + " ms");
        }
        if (startWhen < 0) {
            throw new IllegalArgumentException("start-when must be >= 0, got " + startWhen);
        }
        if (setup.lockstep() != (clock == ClockMode.LOCKSTEP)) {
            throw new IllegalArgumentException("match setup and clock disagree on lockstep");
        }
    }

    /**
     * These settings without the lockstep wait: a missing answer is missing for good (it was lost), so the
     * tick steps on at once with the robot's previous command, as the wait's end would.
     */
    public EngineSettings withoutLockstepWait() {
        return new EngineSettings(setup, clock, failsafeMillis, 0, autoStart, startWhen, fclDir);
    }

    /** A headless in-process match that starts at once and runs as fast as it can. */
    public static EngineSettings inProcess(MatchSetup setup) {
        MatchSetup s = new MatchSetup(setup.seed(), setup.minutes(), setup.tickMs(), setup.west(), setup.east(), true);
        return new EngineSettings(s, ClockMode.LOCKSTEP, DEFAULT_FAILSAFE_MS, DEFAULT_LOCKSTEP_TIMEOUT_MS, true, 0, null);
    }
}
