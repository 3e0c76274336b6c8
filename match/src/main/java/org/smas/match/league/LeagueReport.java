package org.smas.match.league;

import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import org.smas.match.summary.JsonFiles;
import org.smas.match.tournament.Csv;

/**
 * A league's files: {@code league.json} (the standings in table order, the head-to-head records, the targets),
 * {@code league.csv} (one row per match), {@code league.md} and the plots {@code standings.png} and
 * {@code head-to-head.png}. All of it follows from the plan and the results alone, so a merged set of shards
 * writes the same files, byte for byte, as one run.
 */
final class LeagueReport {
    public static final String JSON = "league.json";
    public static final String CSV = "league.csv";
    public static final String MARKDOWN = "league.md";
    public static final String STANDINGS_PNG = "standings.png";
    public static final String HEAD_TO_HEAD_PNG = "head-to-head.png";
    static final List<String> CSV_COLUMNS = List.of("seed", "west", "east", "status", "goals_west", "goals_east",
            "score", "result", "ticks", "west_passes_kicked", "west_passes_completed", "east_passes_kicked",
            "east_passes_completed");
    static final String METHOD = "Bradley–Terry (ties as half wins, one virtual draw per pair), fitted by the MM "
            + "algorithm on all matches; rating 1500 + 400 log₁₀ strength, mean 1500; 95 % CI: percentile bootstrap "
            + "over seeds, " + BradleyTerry.RESAMPLES + " resamples, bootstrap seed " + BradleyTerry.BOOTSTRAP_SEED;

    private LeagueReport() {
    }

    /** The table, head-to-head and verdicts of some results. */
    public record Tables(List<Standings.Row> standings, List<HeadToHead.Cell> headToHead, List<LeagueTargets.Verdict> targets) {
        static Tables of(LeagueResults r) {
            List<LeagueTeam> teams = r.plan().teams();
            List<Standings.Row> table = Standings.of(teams, r.played(), BradleyTerry.rate(teams, r.played()));
            return new Tables(table, HeadToHead.of(teams, r.played()), LeagueTargets.judge(r.plan(), r.played(), table));
        }
    }

    /** Writes the files; returns the tables they show. */
    public static Tables write(Path out, LeagueResults results) throws IOException {
        Files.createDirectories(out);
        Tables t = Tables.of(results);
        JsonFiles.write(out.resolve(JSON), json(results, t));
        Files.writeString(out.resolve(CSV), csv(results));
        Files.writeString(out.resolve(MARKDOWN), LeagueMarkdown.of(results, t));
        LeaguePlots.standings(t.standings(), out.resolve(STANDINGS_PNG));
        LeaguePlots.headToHead(results.plan().teams(), t.headToHead(), out.resolve(HEAD_TO_HEAD_PNG));
        return t;
    }

    static ObjectNode json(LeagueResults r, Tables t) {
        ObjectNode n = JsonNodeFactory.instance.objectNode();
        n.set("plan", r.plan().describe());
        n.put("matches", r.played().size());
        n.put("failed", r.failures().size());
        n.put("rating_method", METHOD);
        ArrayNode standings = n.putArray("standings");
        for (Standings.Row row : t.standings()) {
            ObjectNode s = standings.addObject();
            s.put("team", row.team());
            s.put("played", row.played());
            s.put("won", row.won());
            s.put("drawn", row.drawn());
            s.put("lost", row.lost());
            s.put("goals_for", row.goalsFor());
            s.put("goals_against", row.goalsAgainst());
            s.put("points", row.points());
            number(s, "rating", row.rating());
            if (row.ci() == null) {
                s.putNull("rating_ci");
            } else {
                ArrayNode ci = s.putArray("rating_ci");
                ci.add(round(row.ci().low()));
                ci.add(round(row.ci().high()));
            }
        }
        ArrayNode h2h = n.putArray("head_to_head");
        for (HeadToHead.Cell c : t.headToHead()) {
            ObjectNode cell = record(h2h.addObject(), c.all());
            cell.put("team", c.team());
            cell.put("opponent", c.opponent());
            record(cell.putObject("west"), c.west());
            record(cell.putObject("east"), c.east());
        }
        ArrayNode targets = n.putArray("targets");
        t.targets().forEach(v -> targets.addObject().put("target", v.what()).put("figure", v.figure())
                .put("verdict", v.verdict()));
        return n;
    }

    private static ObjectNode record(ObjectNode n, Standings.Record r) {
        n.put("played", r.played());
        n.put("won", r.won());
        n.put("drawn", r.drawn());
        n.put("lost", r.lost());
        n.put("goals_for", r.goalsFor());
        n.put("goals_against", r.goalsAgainst());
        number(n, "mean_goal_diff", r.meanGoalDiff());
        return n;
    }

    private static void number(ObjectNode n, String field, double v) {
        if (Double.isNaN(v)) {
            n.putNull(field);
        } else {
            n.put(field, round(v));
        }
    }

    /** Four decimals: the same text on every machine and after any merge. */
    static double round(double v) {
        return Math.round(v * 10_000) / 10_000.0;
    }

    /** Every fixture, played or failed, in the plan's order. */
    static String csv(LeagueResults r) {
        StringBuilder b = new StringBuilder(String.join(",", CSV_COLUMNS)).append('\n');
        java.util.Map<String, Played> played = new java.util.HashMap<>();
        r.played().forEach(p -> played.put(p.fixture().name(), p));
        for (Fixture f : r.plan().fixtures()) {
            b.append(f.seed()).append(',').append(Csv.field(f.west().label())).append(',')
                    .append(Csv.field(f.east().label())).append(',');
            Played p = played.get(f.name());
            if (p == null) {
                b.append("failed").append(",".repeat(CSV_COLUMNS.size() - 4));
            } else {
                MatchOutcome o = p.outcome();
                b.append(String.join(",", "ok", Integer.toString(o.goalsWest()), Integer.toString(o.goalsEast()),
                        o.score(), o.winner(), Long.toString(o.ticks()), Long.toString(o.west().kicked()),
                        Long.toString(o.west().completed()), Long.toString(o.east().kicked()),
                        Long.toString(o.east().completed())));
            }
            b.append('\n');
        }
        return b.toString();
    }

    static String fmt(double v, String pattern) {
        return Double.isNaN(v) ? "–" : String.format(Locale.ROOT, pattern, v);
    }
}
