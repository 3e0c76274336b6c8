package org.smas.ui.panel;

import java.util.Locale;

/** The match clock as the panel shows it: simulated time played and the match length, to a tenth of a second. */
final class MatchClock {
    private MatchClock() {
    }

    /** {@code m:ss.t}, e.g. {@code 12:05.3}. */
    static String format(double seconds) {
        long tenths = Math.max(0, (long) Math.floor(seconds * 10 + 1e-9));
        long minutes = tenths / 600;
        long s = tenths / 10 % 60;
        return String.format(Locale.ROOT, "%d:%02d.%d", minutes, s, tenths % 10);
    }

    /** {@code played / length}. */
    static String of(double played, double length) {
        return format(played) + " / " + format(length);
    }
}
