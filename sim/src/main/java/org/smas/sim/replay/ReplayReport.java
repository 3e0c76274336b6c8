package org.smas.sim.replay;

/**
 * Outcome of replaying a log.
 *
 * @param ticksVerified ticks whose frame and actions matched
 * @param truncated     the log stops before its end line (a killed writer); not an error by itself
 * @param divergence    the first difference, or {@code null}
 * @param scoreWest     score of the replayed match where it stopped
 * @param scoreEast     score of the replayed match where it stopped
 */
public record ReplayReport(long ticksVerified, boolean truncated, Divergence divergence, int scoreWest,
                           int scoreEast) {

    /** Everything present in the log matched. */
    public boolean matches() {
        return divergence == null;
    }

    /** One line for a human. */
    public String describe() {
        if (divergence != null) {
            return "replay DIVERGES at " + divergence + " (" + ticksVerified + " ticks matched before)";
        }
        String score = "score " + scoreWest + "-" + scoreEast;
        if (truncated) {
            return "log ends at tick " + ticksVerified + " (truncated): no '# end' line; all " + ticksVerified
                    + " recorded ticks match, " + score;
        }
        return "replay OK: " + ticksVerified + " ticks match, " + score;
    }
}
