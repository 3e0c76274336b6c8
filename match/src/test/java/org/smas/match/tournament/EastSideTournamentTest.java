package org.smas.match.tournament;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.smas.match.launch.MatchConfig;
import org.smas.protocol.Side;

/** {@code --side east}: the teams under test play east, the opponent west, and goals "for" are the east ones. */
class EastSideTournamentTest {
    @TempDir
    Path tmp;

    @Test
    void theComparedTeamsPlayEastAgainstTheWestTeam() throws Exception {
        FakeRunner runner = new FakeRunner();
        Path out = tmp.resolve("t");
        TournamentTest.Run r = TournamentTest.run(runner, "--side", "east", "--west", "baseline", "--compare",
                "coached", "dmod", "--seeds", "3", "--out", out.toString());
        assertThat(r.exit()).as(r.err()).isZero();
        for (MatchConfig c : runner.configs) {
            assertThat(c.west().label()).isEqualTo("baseline");
        }
        assertThat(runner.configs).anySatisfy(c -> assertThat(c.coachedSide()).isEqualTo(Side.EAST));
        List<String> csv = Files.readAllLines(out.resolve("matches.csv"));
        assertThat(csv).hasSize(7);
        assertThat(csv.get(1)).startsWith("coached,1,ok,baseline,remote,");
        assertThat(csv).anySatisfy(l -> assertThat(l).startsWith("dmod,1,ok,baseline,dmod,"));
        String plan = Files.readString(out.resolve("plan.json"));
        assertThat(plan).contains("\"side\" : \"east\"", "\"west\" : \"baseline\"").doesNotContain("\"east\" :");
        TournamentPlan back = TournamentPlan.fromJson(org.smas.match.summary.JsonFiles.readObject(out.resolve("plan.json")));
        assertThat(back.side()).isEqualTo(Side.EAST);
        assertThat(back.opponent()).isEqualTo("baseline");
    }

    @Test
    void goalsForAreTheTestedSidesGoals() {
        var summary = new com.fasterxml.jackson.databind.ObjectMapper().createObjectNode();
        summary.put("seed", 5).put("west", "dmod").put("east", "remote");
        summary.putObject("score").put("west", 1).put("east", 4);
        MatchRow east = MatchRow.of("coached", Side.EAST, summary);
        assertThat(east.goalsFor()).isEqualTo(4);
        assertThat(east.goalsAgainst()).isEqualTo(1);
        assertThat(east.result()).isEqualTo("W");
        assertThat(MatchRow.of("coached", summary).goalsFor()).isEqualTo(1);
    }
}
