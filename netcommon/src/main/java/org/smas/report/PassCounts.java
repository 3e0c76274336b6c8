package org.smas.report;

/**
 * The simulator's count of pass outcomes, by the honest count (docs/PASSES.md): one pass order makes at most
 * one pass, a pass counts only when the ball travelled at least {@link #MIN_TRAVEL} from the kick to where the
 * pass ended, and a pass still under way is not counted.
 *
 * @param started     passes kicked and ended, the ball having travelled at least {@link #MIN_TRAVEL}
 * @param shortPasses passes that ended with the ball less than {@link #MIN_TRAVEL} from the kick (the passer
 *                    touched it over, or it was blocked at once): not in {@code started} or any outcome
 * @param openAtEnd   a pass kicked and still under way (at the final whistle, in a match's report): 0 or 1
 * @param openPasser  the robot that kicked that pass, 0 when none (so a side's own figures can count it; a report
 *                    written before this field reads as 0)
 */
public record PassCounts(long started, long completed, long completedByOtherTeammate, long intercepted,
                         long outOfPlay, long expired, long shortPasses, long openAtEnd, int openPasser) {

    /** Field units the ball must travel for a pass to count (about four robot radii). */
    public static final double MIN_TRAVEL = 0.25;

    /** Counts without short or open passes. */
    public PassCounts(long started, long completed, long completedByOtherTeammate, long intercepted, long outOfPlay,
                      long expired) {
        this(started, completed, completedByOtherTeammate, intercepted, outOfPlay, expired, 0, 0, 0);
    }

    /** Out of play or expired. */
    public long lost() {
        return outOfPlay + expired;
    }
}
