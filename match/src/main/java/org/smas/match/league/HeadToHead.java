package org.smas.match.league;

import java.util.ArrayList;
import java.util.List;

/**
 * Every ordered pair's record: the team's results against the opponent, over all its matches with it and on
 * each side apart.
 */
final class HeadToHead {
    private HeadToHead() {
    }

    /** The team's record against the opponent: in all, playing west, playing east. */
    public record Cell(String team, String opponent, Standings.Record all, Standings.Record west,
                       Standings.Record east) {
    }

    /** Every ordered pair of different teams, row by row in the teams' order. */
    public static List<Cell> of(List<LeagueTeam> teams, List<Played> played) {
        List<Cell> out = new ArrayList<>();
        for (LeagueTeam t : teams) {
            for (LeagueTeam o : teams) {
                if (!t.equals(o)) {
                    out.add(cell(t, o, played));
                }
            }
        }
        return out;
    }

    static Cell cell(LeagueTeam t, LeagueTeam o, List<Played> played) {
        List<Played> asWest = played.stream().filter(p -> p.fixture().west().equals(t) && p.fixture().east().equals(o))
                .toList();
        List<Played> asEast = played.stream().filter(p -> p.fixture().east().equals(t) && p.fixture().west().equals(o))
                .toList();
        List<Played> all = new ArrayList<>(asWest);
        all.addAll(asEast);
        return new Cell(t.label(), o.label(), Standings.Record.of(t, all), Standings.Record.of(t, asWest),
                Standings.Record.of(t, asEast));
    }
}
