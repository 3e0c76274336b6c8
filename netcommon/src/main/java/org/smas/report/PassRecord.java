package org.smas.report;

import com.fasterxml.jackson.annotation.JsonProperty;

/**
 * One pass kicked, as the simulator saw it.
 *
 * @param plannedTick tick of the coach's instruction that ordered it, or null
 * @param length      distance from the ball to the receiver at the kick (rounded to 0.001), or null if unknown
 * @param travel      distance the ball travelled from the kick to where the pass ended (rounded to 0.001)
 * @param shortPass   whether {@code travel} is under {@link PassCounts#MIN_TRAVEL}: reported, not counted
 * @param outcome     completed, completed_by_teammate, intercepted, out_of_play or expired
 * @param touchedBy   the robot whose touch ended it (0 when none)
 */
public record PassRecord(Long plannedTick, long kickTick, long endTick, int passer, int receiver, Double length,
                         double travel, @JsonProperty("short") boolean shortPass, String outcome, int touchedBy) {
}
