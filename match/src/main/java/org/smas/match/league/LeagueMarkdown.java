package org.smas.match.league;

import java.util.List;
import java.util.Locale;

/** {@code league.md}: the standings, the head-to-head records, the rating method and the targets' verdicts. */
final class LeagueMarkdown {
    private LeagueMarkdown() {
    }

    static String of(LeagueResults r, LeagueReport.Tables t) {
        LeaguePlan plan = r.plan();
        StringBuilder b = new StringBuilder("# League\n\n");
        b.append(String.format(Locale.ROOT, "%d teams, seeds %s, %s min a match, %s, engine %s: %d matches played",
                plan.teams().size(), plan.seeds(), plan.minutes(), plan.bothSides() ? "each pair on both sides"
                        : "the first-named team of each pair west", plan.engine().label(), r.played().size()));
        b.append(r.failures().isEmpty() ? ".\n\n" : ", " + r.failures().size() + " failed.\n\n");
        b.append("## Standings\n\n| # | team | P | W | D | L | GF | GA | GD | Pts | rating | 95 % CI |\n")
                .append("|---|---|---|---|---|---|---|---|---|---|---|---|\n");
        int place = 1;
        for (Standings.Row s : t.standings()) {
            b.append(String.format(Locale.ROOT, "| %d | %s | %d | %d | %d | %d | %d | %d | %+d | %d | %s | %s |%n",
                    place++, s.team(), s.played(), s.won(), s.drawn(), s.lost(), s.goalsFor(), s.goalsAgainst(),
                    s.goalDiff(), s.points(), LeagueReport.fmt(s.rating(), "%.0f"), s.ci() == null ? "–"
                            : String.format(Locale.ROOT, "%.0f–%.0f", s.ci().low(), s.ci().high())));
        }
        b.append("\nPoints: 3 a win, 1 a draw; ties broken by goal difference, then goals for, then name.\n\n");
        b.append("Rating: ").append(LeagueReport.METHOD).append(". Bradley–Terry rather than Elo because it fits all ")
                .append("matches at once: Elo depends on the order matches are fed in, and a league's matches end in ")
                .append("any order across jobs and shards.\n\n");
        headToHead(b, plan.teams(), t.headToHead());
        if (!t.targets().isEmpty()) {
            b.append("## Targets\n\n| target | figure | verdict |\n|---|---|---|\n");
            t.targets().forEach(v -> b.append("| ").append(v.what()).append(" | ").append(v.figure()).append(" | **")
                    .append(v.verdict()).append("** |\n"));
            b.append('\n');
        }
        if (!r.failures().isEmpty()) {
            b.append("## Failed matches\n\n");
            r.failures().forEach(f -> b.append("- ").append(f.fixture().pair()).append(" seed ")
                    .append(f.fixture().seed()).append(": ").append(f.reason()).append('\n'));
            b.append('\n');
        }
        b.append("Files: league.json, league.csv (one row per match), standings.png, head-to-head.png.\n");
        return b.toString();
    }

    /** Rows: the team; columns: its opponent; each cell W-D-L, goals and mean goal difference, all sides. */
    private static void headToHead(StringBuilder b, List<LeagueTeam> teams, List<HeadToHead.Cell> cells) {
        b.append("## Head to head\n\nThe row team's record against the column team (W-D-L, goals for–against, mean ")
                .append("goal difference), then as west and as east.\n\n| team |");
        teams.forEach(o -> b.append(' ').append(o.label()).append(" |"));
        b.append("\n|---|").append("---|".repeat(teams.size())).append('\n');
        for (LeagueTeam t : teams) {
            b.append("| ").append(t.label()).append(" |");
            for (LeagueTeam o : teams) {
                HeadToHead.Cell c = cells.stream().filter(x -> x.team().equals(t.label())
                        && x.opponent().equals(o.label())).findFirst().orElse(null);
                b.append(' ').append(c == null ? "–" : cell(c.all()) + "<br>W " + cell(c.west()) + "<br>E "
                        + cell(c.east())).append(" |");
            }
            b.append('\n');
        }
        b.append('\n');
    }

    private static String cell(Standings.Record r) {
        if (r.played() == 0) {
            return "–";
        }
        return String.format(Locale.ROOT, "%d-%d-%d, %d–%d, %+.2f", r.won(), r.drawn(), r.lost(), r.goalsFor(),
                r.goalsAgainst(), r.meanGoalDiff());
    }
}
