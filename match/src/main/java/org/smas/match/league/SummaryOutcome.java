package org.smas.match.league;

import com.fasterxml.jackson.databind.JsonNode;
import org.smas.protocol.Side;

/**
 * Reads a league's few figures from a match summary ({@code smas match --summary}): the score, the ticks and
 * the coach's passes, which are the coached team's, on whichever side it plays. The only class that knows the
 * summary's fields.
 */
final class SummaryOutcome {
    private SummaryOutcome() {
    }

    static MatchOutcome of(JsonNode summary, Side coached) {
        JsonNode p = summary.path("passes");
        MatchOutcome.Passes passes = new MatchOutcome.Passes(p.path("kicked").asLong(), p.path("completed").asLong());
        MatchOutcome.Passes none = MatchOutcome.Passes.NONE;
        return new MatchOutcome(summary.path("score").path("west").asInt(), summary.path("score").path("east").asInt(),
                summary.path("ticks").asLong(), coached == Side.WEST ? passes : none,
                coached == Side.EAST ? passes : none);
    }
}
