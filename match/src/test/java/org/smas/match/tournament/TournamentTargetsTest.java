package org.smas.match.tournament;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import org.junit.jupiter.api.Test;

/** tournament.md's Targets section: each team's wins, pass success and goal ratio judged against the design's figures. */
class TournamentTargetsTest {

    private static Aggregate.TeamTotals team(String name, int matches, int wins, long goalsFor, long goalsAgainst,
            long kicked, long completed) {
        return new Aggregate.TeamTotals(name, matches, 0, wins, 0, matches - wins, goalsFor, goalsAgainst, kicked,
                kicked, completed, 0, kicked - completed, 0, 0);
    }

    @Test
    void figuresOnEachSideOfATargetAreMetOrMissed() {
        String md = TournamentReport.targets("dmod", List.of(
                // 7 of 10 wins, 9 of 10 passes, 5 : 4 goals = 1.25: all exactly at the limits
                team("at the limits", 10, 7, 5, 4, 10, 9),
                // 6 of 10 wins, 89 of 100 passes, 124 : 100 goals: each just short
                team("just short", 10, 6, 124, 100, 100, 89)));

        assertThat(md).contains("## Targets", "east here: dmod",
                "| team | win % (≥ 70 % of matches) | pass success % (≥ 90 %) | goals for ÷ against (≥ 1.25×) |",
                "| at the limits | 70.0 **met** | 90.0 **met** | 1.25 **met** |",
                "| just short | 60.0 **missed** | 89.0 **missed** | 1.24 **missed** |");
    }

    @Test
    void aTeamWithoutPassesOrGoalsHasNoFigureAndOneThatConcededNoneHasAnInfiniteRatio() {
        String md = TournamentReport.targets("dmod", List.of(team("quiet", 2, 0, 0, 0, 0, 0),
                team("clean sheet", 2, 2, 3, 0, 0, 0)));

        assertThat(md).contains("| quiet | 0.0 **missed** | – **no figure** | – **no figure** |",
                "| clean sheet | 100.0 **met** | – **no figure** | ∞ **met** |");
    }
}
