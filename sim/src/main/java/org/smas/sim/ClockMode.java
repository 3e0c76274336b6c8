package org.smas.sim;

import java.util.Locale;

/** How ticks are paced. */
public enum ClockMode {
    /** A tick every tick length of wall time (40 Hz at 25 ms), as in the design. */
    REALTIME,
    /**
     * The next tick starts as soon as every remote robot has answered the current frame, or after the
     * per-tick timeout: matches with real processes run faster than real time and reproduce exactly.
     */
    LOCKSTEP;

    public String label() {
        return name().toLowerCase(Locale.ROOT);
    }

    /** The clock a match set-up announces. */
    public static ClockMode of(org.smas.sim.play.MatchSetup setup) {
        return setup.lockstep() ? LOCKSTEP : REALTIME;
    }

    public static ClockMode parse(String s) {
        for (ClockMode m : values()) {
            if (m.label().equalsIgnoreCase(s.trim())) {
                return m;
            }
        }
        throw new IllegalArgumentException("clock must be realtime or lockstep, got '" + s + "'");
    }
}
