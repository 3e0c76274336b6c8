package org.smas.report;

/**
 * The simulator's count of pass outcomes.
 *
 * @param started a pass kick with its receiver
 */
public record PassCounts(long started, long completed, long completedByOtherTeammate, long intercepted,
                         long outOfPlay, long expired) {

    /** Out of play or expired. */
    public long lost() {
        return outOfPlay + expired;
    }
}
