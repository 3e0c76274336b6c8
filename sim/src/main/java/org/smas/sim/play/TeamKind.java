package org.smas.sim.play;

import java.util.Locale;

/** Who plays a side: robots commanded over the network, or one of the built-in in-process teams. */
public enum TeamKind {
    /** Commanded over UDP by robot control systems. */
    REMOTE,
    /** Our robot behaviours played without a coach. */
    BASELINE,
    /** The DMod-style heuristic opponent. */
    DMOD;

    public String label() {
        return name().toLowerCase(Locale.ROOT);
    }

    public static TeamKind parse(String s) {
        for (TeamKind k : values()) {
            if (k.label().equalsIgnoreCase(s.trim())) {
                return k;
            }
        }
        throw new IllegalArgumentException("team must be remote, baseline or dmod, got '" + s + "'");
    }
}
