package org.smas.sim.series;

import java.util.Locale;

/** Why a situation of a series stopped. */
enum SituationEnd {
    /** The simulator's pass tracker closed a pass (completed, intercepted, out of play, expired). */
    PASS_ENDED,
    /** No pass was under way once the kick window had passed. */
    NOT_KICKED,
    /** The situation reached the match length (--minutes) first. */
    TIME_LIMIT;

    public String label() {
        return name().toLowerCase(Locale.ROOT);
    }
}
