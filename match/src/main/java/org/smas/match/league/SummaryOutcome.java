package org.smas.match.league;

import com.fasterxml.jackson.databind.JsonNode;
import java.util.Collection;
import java.util.Locale;
import org.smas.protocol.Side;

/**
 * Reads a league's few figures from a match summary ({@code smas match --summary}): the score, the ticks and
 * each coached team's passes ({@code passes_by_side}: two coached teams each get their own). The only class that
 * knows the summary's fields.
 */
final class SummaryOutcome {
    private SummaryOutcome() {
    }

    static MatchOutcome of(JsonNode summary, Collection<Side> coached) {
        return new MatchOutcome(summary.path("score").path("west").asInt(), summary.path("score").path("east").asInt(),
                summary.path("ticks").asLong(), passes(summary, Side.WEST, coached),
                passes(summary, Side.EAST, coached));
    }

    /** The side's passes; none for a side without a coach. */
    private static MatchOutcome.Passes passes(JsonNode summary, Side side, Collection<Side> coached) {
        if (!coached.contains(side)) {
            return MatchOutcome.Passes.NONE;
        }
        JsonNode p = summary.path("passes_by_side").path(side.name().toLowerCase(Locale.ROOT));
        return new MatchOutcome.Passes(p.path("kicked").asLong(), p.path("completed").asLong());
    }
}
