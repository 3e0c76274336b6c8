package org.smas.match.league;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;

/**
 * The league table: each team's record over the matches it played, in table order — points (3 a win, 1 a
 * draw), then goal difference, then goals for, then the team's name.
 */
final class Standings {
    private Standings() {
    }

    /** One row of the table; {@code rating} and {@code ci} from {@link BradleyTerry}. */
    public record Row(String team, int played, int won, int drawn, int lost, int goalsFor, int goalsAgainst,
                      double rating, BradleyTerry.Interval ci) {
        public int points() {
            return 3 * won + drawn;
        }

        public int goalDiff() {
            return goalsFor - goalsAgainst;
        }
    }

    public static final Comparator<Row> TABLE_ORDER = Comparator.comparingInt(Row::points).reversed()
            .thenComparing(Comparator.comparingInt(Row::goalDiff).reversed())
            .thenComparing(Comparator.comparingInt(Row::goalsFor).reversed())
            .thenComparing(Row::team);

    /** The table of {@code teams} over {@code played}, with each team's rating. */
    public static List<Row> of(List<LeagueTeam> teams, List<Played> played, BradleyTerry.Ratings ratings) {
        List<Row> rows = new ArrayList<>();
        for (int i = 0; i < teams.size(); i++) {
            LeagueTeam t = teams.get(i);
            Record r = Record.of(t, played.stream().filter(p -> p.involves(t)).toList());
            rows.add(new Row(t.label(), r.played(), r.won(), r.drawn(), r.lost(), r.goalsFor(), r.goalsAgainst(),
                    ratings.rating()[i], ratings.ci().get(i)));
        }
        rows.sort(TABLE_ORDER);
        return rows;
    }

    /** A team's results over some matches, from its own side of each. */
    public record Record(int played, int won, int drawn, int lost, int goalsFor, int goalsAgainst) {
        static Record of(LeagueTeam team, List<Played> matches) {
            int won = 0;
            int drawn = 0;
            int lost = 0;
            int gf = 0;
            int ga = 0;
            for (Played p : matches) {
                int f = p.goalsOf(team);
                int a = p.goalsAgainst(team);
                gf += f;
                ga += a;
                if (f > a) {
                    won++;
                } else if (f == a) {
                    drawn++;
                } else {
                    lost++;
                }
            }
            return new Record(matches.size(), won, drawn, lost, gf, ga);
        }

        /** Wins in percent of the matches; NaN for none. */
        public double winPct() {
            return played == 0 ? Double.NaN : 100.0 * won / played;
        }

        /** Mean goal difference; NaN for no match. */
        public double meanGoalDiff() {
            return played == 0 ? Double.NaN : (double) (goalsFor - goalsAgainst) / played;
        }
    }
}
