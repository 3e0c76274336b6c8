package org.smas.match.league;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.smas.protocol.Side;

/** A league's figures from a match summary: each coached team's own passes. */
class SummaryOutcomeTest {
    private static final String SUMMARY = """
            {"score": {"west": 2, "east": 1}, "ticks": 1200,
             "passes": {"kicked": 9, "completed": 7},
             "passes_by_side": {"west": {"kicked": 5, "completed": 4}, "east": {"kicked": 4, "completed": 3}}}""";

    @Test
    void twoCoachedTeamsEachGetTheirOwnPasses() throws Exception {
        JsonNode s = new ObjectMapper().readTree(SUMMARY);
        MatchOutcome both = SummaryOutcome.of(s, List.of(Side.WEST, Side.EAST));
        assertThat(both.west()).isEqualTo(new MatchOutcome.Passes(5, 4));
        assertThat(both.east()).isEqualTo(new MatchOutcome.Passes(4, 3));
        assertThat(both.score()).isEqualTo("2-1");
        MatchOutcome eastOnly = SummaryOutcome.of(s, List.of(Side.EAST));
        assertThat(eastOnly.west()).as("no coach, no passes").isEqualTo(MatchOutcome.Passes.NONE);
        assertThat(eastOnly.east()).isEqualTo(new MatchOutcome.Passes(4, 3));
    }
}
