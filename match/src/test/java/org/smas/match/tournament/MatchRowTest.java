package org.smas.match.tournament;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import org.junit.jupiter.api.Test;
import org.smas.protocol.Side;

/** A tournament's row of a match: the passes of the team under test's side. */
class MatchRowTest {
    private static final ObjectMapper JSON = new ObjectMapper();

    @Test
    void theTeamUnderTestCountsItsOwnSidesPasses() throws Exception {
        JsonNode s = JSON.readTree("""
                {"seed": 3, "west": "remote", "east": "remote", "score": {"west": 0, "east": 2}, "ticks": 1200,
                 "passes": {"planned": 12, "kicked": 9, "completed": 7, "short": 2},
                 "passes_by_side": {"west": {"kicked": 5, "completed": 4, "short": 1},
                                    "east": {"kicked": 4, "completed": 3, "intercepted": 1, "short": 1}}}""");
        MatchRow east = MatchRow.of("coached", Side.EAST, s);
        assertThat(east.goalsFor()).isEqualTo(2);
        assertThat(east.passesKicked()).isEqualTo(4);
        assertThat(east.passesCompleted()).isEqualTo(3);
        assertThat(east.passesIntercepted()).isEqualTo(1);
        assertThat(east.passesShort()).isEqualTo(1);
        assertThat(east.passesPlanned()).as("no planned count per side: the summary's coach's").isEqualTo(12);
        assertThat(MatchRow.of("coached", Side.WEST, s).passesKicked()).isEqualTo(5);
    }

    /** Two coached teams: the east team's planned passes are its own coach's, not the west coach's. */
    @Test
    void eachCoachedSideCountsItsOwnPlannedPasses() throws Exception {
        JsonNode s = JSON.readTree("""
                {"seed": 3, "west": "remote", "east": "remote", "score": {"west": 1, "east": 1}, "ticks": 1200,
                 "passes": {"planned": 12, "kicked": 9, "completed": 7},
                 "passes_by_side": {"west": {"planned": 12, "kicked": 5, "completed": 4},
                                    "east": {"planned": 6, "kicked": 4, "completed": 3}}}""");
        assertThat(MatchRow.of("coached", Side.EAST, s).passesPlanned()).isEqualTo(6);
        assertThat(MatchRow.of("coached", Side.WEST, s).passesPlanned()).isEqualTo(12);
    }

    /** Two coached teams: each side's goalie swaps are its own coach's; a summary without them has the first one's. */
    @Test
    void eachCoachedSideCountsItsOwnGoalieSwaps() throws Exception {
        JsonNode s = JSON.readTree("""
                {"seed": 3, "score": {"west": 1, "east": 1}, "coach": {"goalie_swaps": 4},
                 "coach_by_side": {"west": {"goalie_swaps": 4}, "east": {"goalie_swaps": 9}}}""");
        assertThat(MatchRow.of("coached", Side.EAST, s).goalieSwaps()).isEqualTo(9);
        assertThat(MatchRow.of("coached", Side.WEST, s).goalieSwaps()).isEqualTo(4);
        JsonNode older = JSON.readTree("""
                {"seed": 3, "score": {"west": 1, "east": 1}, "coach": {"goalie_swaps": 4}}""");
        assertThat(MatchRow.of("coached", Side.EAST, older).goalieSwaps()).isEqualTo(4);
    }

    @Test
    void aSummaryWithoutSidesCountsTheMatchsPasses() throws Exception {
        JsonNode s = JSON.readTree("""
                {"seed": 3, "score": {"west": 1, "east": 0}, "passes": {"kicked": 9, "completed": 7}}""");
        assertThat(MatchRow.of("coached", Side.WEST, s).passesKicked()).isEqualTo(9);
    }
}
