package org.smas.coach.passes;

import java.util.Locale;

/**
 * Which passes the coach plans. {@link #DESIGN} is the pure pattern match of SPEC §4; {@link #SMART} plans only
 * the matches {@link WorthwhilePass} finds worth the risk (a lost pass costs more than it gains); {@link #RATED}
 * those that {@link PassRating}'s interception model expects to arrive and to gain ground.
 */
public enum PassPolicy {
    DESIGN,
    SMART,
    /** The §4 match rated by {@link PassRating}'s interception model. */
    RATED;

    /** Parses {@code design} or {@code smart} (any case). */
    public static PassPolicy parse(String text) {
        try {
            return valueOf(text.trim().toUpperCase(Locale.ROOT));
        } catch (IllegalArgumentException | NullPointerException e) {
            throw new IllegalArgumentException("pass policy must be design, smart or rated, got " + text);
        }
    }
}
