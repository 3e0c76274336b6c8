package org.smas.match.league;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import org.junit.jupiter.api.Test;

class StandingsTest {
    private final List<LeagueTeam> teams = LeaguePlanTest.teams("dmod", "baseline", "coached");
    private final LeagueTeam dmod = teams.get(0);
    private final LeagueTeam baseline = teams.get(1);
    private final LeagueTeam coached = teams.get(2);

    private static Played match(long seed, LeagueTeam w, LeagueTeam e, int gw, int ge) {
        return new Played(new Fixture(seed, w, e, 1), new MatchOutcome(gw, ge, 10, MatchOutcome.Passes.NONE,
                MatchOutcome.Passes.NONE));
    }

    @Test
    void tableOrdersByPointsThenGoalDifferenceThenGoalsForThenName() {
        List<Played> played = List.of(
                match(1, coached, baseline, 2, 0), // coached W
                match(1, baseline, dmod, 1, 1),    // draw
                match(1, dmod, coached, 3, 1),     // dmod W
                match(2, coached, dmod, 1, 1),     // draw
                match(2, baseline, coached, 0, 0), // draw
                match(2, dmod, baseline, 0, 2));   // baseline W
        List<Standings.Row> t = Standings.of(teams, played, BradleyTerry.rate(teams, played));
        // coached: W D D L = 5 pts, GD 0, GF 4; dmod: W D D L = 5 pts, GD 0, GF 5; baseline: W D D L = 5, GD 0, GF 3
        assertThat(t).extracting(Standings.Row::team).containsExactly("dmod", "coached", "baseline");
        Standings.Row d = t.get(0);
        assertThat(List.of(d.played(), d.won(), d.drawn(), d.lost(), d.goalsFor(), d.goalsAgainst(), d.points()))
                .containsExactly(4, 1, 2, 1, 5, 5, 5);
    }

    @Test
    void tiesOnEverythingFallBackToTheName() {
        List<Played> played = List.of(match(1, dmod, baseline, 1, 1));
        List<Standings.Row> t = Standings.of(teams.subList(0, 2), played, BradleyTerry.rate(teams.subList(0, 2),
                played));
        assertThat(t).extracting(Standings.Row::team).containsExactly("baseline", "dmod");
    }

    @Test
    void headToHeadGivesEachOrderedPairItsRecordInAllAndBySide() {
        List<Played> played = List.of(match(1, coached, dmod, 3, 0), match(1, dmod, coached, 1, 1),
                match(2, coached, dmod, 0, 1), match(2, dmod, coached, 0, 2));
        List<HeadToHead.Cell> cells = HeadToHead.of(teams, played);
        assertThat(cells).hasSize(6);
        HeadToHead.Cell c = cells.stream().filter(x -> x.team().equals("coached") && x.opponent().equals("dmod"))
                .findFirst().orElseThrow();
        assertThat(c.all()).isEqualTo(new Standings.Record(4, 2, 1, 1, 6, 2));
        assertThat(c.all().meanGoalDiff()).isEqualTo(1.0);
        assertThat(c.west()).isEqualTo(new Standings.Record(2, 1, 0, 1, 3, 1));
        assertThat(c.east()).isEqualTo(new Standings.Record(2, 1, 1, 0, 3, 1));
        HeadToHead.Cell mirror = cells.stream().filter(x -> x.team().equals("dmod") && x.opponent().equals("coached"))
                .findFirst().orElseThrow();
        assertThat(mirror.all()).isEqualTo(new Standings.Record(4, 1, 1, 2, 2, 6));
        HeadToHead.Cell none = cells.stream().filter(x -> x.team().equals("baseline")).findFirst().orElseThrow();
        assertThat(none.all().played()).isZero();
        assertThat(none.all().meanGoalDiff()).isNaN();
    }
}
