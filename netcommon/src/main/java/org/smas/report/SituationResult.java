package org.smas.report;

import java.util.List;

/** How one situation of a series went: its number and seed, the ticks it took, why it ended and its passes. */
public record SituationResult(int number, long seed, long ticks, String end, List<PassRecord> passes) {
    public SituationResult {
        passes = List.copyOf(passes);
    }
}
