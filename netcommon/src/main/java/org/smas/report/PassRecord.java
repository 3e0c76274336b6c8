package org.smas.report;

/**
 * One pass kicked, as the simulator saw it.
 *
 * @param plannedTick tick of the coach's instruction that ordered it, or null
 * @param length      distance from the ball to the receiver at the kick (rounded to 0.001), or null if unknown
 * @param outcome     completed, completed_by_teammate, intercepted, out_of_play or expired
 * @param touchedBy   the robot whose touch ended it (0 when none)
 */
public record PassRecord(Long plannedTick, long kickTick, long endTick, int passer, int receiver, Double length,
                         String outcome, int touchedBy) {
}
