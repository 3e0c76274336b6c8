package org.smas.match.league;

import com.fasterxml.jackson.databind.JsonNode;

/**
 * Reads a league's few figures from a match summary ({@code smas match --summary}): the score, the ticks and
 * the coach's passes, which are the coached west team's. The only class that knows the summary's fields.
 */
final class SummaryOutcome {
    private SummaryOutcome() {
    }

    static MatchOutcome of(JsonNode summary, boolean coachedWest) {
        JsonNode p = summary.path("passes");
        MatchOutcome.Passes west = coachedWest
                ? new MatchOutcome.Passes(p.path("kicked").asLong(), p.path("completed").asLong())
                : MatchOutcome.Passes.NONE;
        return new MatchOutcome(summary.path("score").path("west").asInt(), summary.path("score").path("east").asInt(),
                summary.path("ticks").asLong(), west, MatchOutcome.Passes.NONE);
    }
}
