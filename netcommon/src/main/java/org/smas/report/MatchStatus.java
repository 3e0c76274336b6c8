package org.smas.report;

/**
 * How a match stands while it is played: the clock, the score and the passes so far.
 *
 * @param state          the game state's label (waiting, running, paused, ended)
 * @param passesKicked   passes kicked so far (in a series: in the current situation)
 */
public record MatchStatus(String state, long tick, long totalTicks, int tickMs, Score score, long passesKicked,
                          long passesCompleted) {

    /** Simulated seconds played. */
    public double seconds() {
        return tick * tickMs / 1000.0;
    }

    /** Simulated seconds of the whole match. */
    public double totalSeconds() {
        return totalTicks * tickMs / 1000.0;
    }
}
