package org.smas.match.tournament;

import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.function.ToDoubleFunction;

/**
 * The totals of a tournament: per west team the matches, wins, draws and losses, goals, passes and goalie
 * swaps, and for a comparison the paired differences. Built only from the match rows, taken in order of
 * team and seed, with no wall times: the same seeds give the same aggregate, byte for byte, however many
 * jobs played them and however they were sharded.
 */
final class Aggregate {
    /** Resamples and seed of the comparison's bootstrap intervals. */
    public static final int BOOTSTRAP_RESAMPLES = 10_000;
    public static final long BOOTSTRAP_SEED = 1;
    public static final double LEVEL = 0.95;

    private Aggregate() {
    }

    /** One team's totals. */
    public record TeamTotals(String team, int matches, int failed, int wins, int draws, int losses, long goalsFor,
                             long goalsAgainst, long passesPlanned, long passesKicked, long passesCompleted,
                             long passesCompletedTeammate, long passesIntercepted, long passesLost,
                             long goalieSwaps) {

        static TeamTotals of(String team, List<MatchRow> rows, int failed) {
            int w = 0;
            int d = 0;
            int l = 0;
            long gf = 0;
            long ga = 0;
            long[] p = new long[7];
            for (MatchRow r : rows) {
                switch (r.result()) {
                    case "W" -> w++;
                    case "D" -> d++;
                    default -> l++;
                }
                gf += r.goalsFor();
                ga += r.goalsAgainst();
                p[0] += r.passesPlanned();
                p[1] += r.passesKicked();
                p[2] += r.passesCompleted();
                p[3] += r.passesCompletedTeammate();
                p[4] += r.passesIntercepted();
                p[5] += r.passesLost();
                p[6] += r.goalieSwaps();
            }
            return new TeamTotals(team, rows.size(), failed, w, d, l, gf, ga, p[0], p[1], p[2], p[3], p[4], p[5], p[6]);
        }

        double perMatch(long v) {
            return matches == 0 ? Double.NaN : (double) v / matches;
        }

        /** Completed over kicked, in percent, over all matches; NaN when none was kicked. */
        public double passSuccessPct() {
            return passesKicked == 0 ? Double.NaN : 100.0 * passesCompleted / passesKicked;
        }

        public double winPct() {
            return matches == 0 ? Double.NaN : 100.0 * wins / matches;
        }

        ObjectNode toJson() {
            ObjectNode n = JsonNodeFactory.instance.objectNode();
            n.put("team", team);
            n.put("matches", matches);
            n.put("failed", failed);
            n.put("wins", wins);
            n.put("draws", draws);
            n.put("losses", losses);
            put(n, "win_pct", winPct());
            n.put("goals_for", goalsFor);
            n.put("goals_against", goalsAgainst);
            n.put("goal_diff", goalsFor - goalsAgainst);
            put(n, "goals_for_per_match", perMatch(goalsFor));
            put(n, "goals_against_per_match", perMatch(goalsAgainst));
            ObjectNode p = n.putObject("passes");
            p.put("planned", passesPlanned);
            p.put("kicked", passesKicked);
            p.put("completed", passesCompleted);
            p.put("completed_teammate", passesCompletedTeammate);
            p.put("intercepted", passesIntercepted);
            p.put("lost", passesLost);
            put(p, "success_pct", passSuccessPct());
            put(p, "kicked_per_match", perMatch(passesKicked));
            put(p, "completed_per_match", perMatch(passesCompleted));
            n.put("goalie_swaps", goalieSwaps);
            put(n, "goalie_swaps_per_match", perMatch(goalieSwaps));
            return n;
        }
    }

    /** One paired difference (first team minus second) over the seeds both played. */
    public record Difference(String metric, int pairs, double meanA, double meanB, double meanDiff,
                             PairedComparison.Interval ci, PairedComparison.Wilcoxon wilcoxon) {

        ObjectNode toJson() {
            ObjectNode n = JsonNodeFactory.instance.objectNode();
            n.put("metric", metric);
            n.put("pairs", pairs);
            put(n, "mean_a", meanA);
            put(n, "mean_b", meanB);
            put(n, "mean_diff", meanDiff);
            ArrayNode ci = n.putArray("ci95");
            if (this.ci != null) {
                ci.add(Csv.round(this.ci.low()));
                ci.add(Csv.round(this.ci.high()));
            }
            ObjectNode w = n.putObject("wilcoxon");
            w.put("n", wilcoxon.n());
            w.put("zeros", wilcoxon.zeros());
            put(w, "w_plus", wilcoxon.wPlus());
            put(w, "w_minus", wilcoxon.wMinus());
            put(w, "z", wilcoxon.z());
            put(w, "p", wilcoxon.p());
            return n;
        }
    }

    /** The metrics a comparison differences, each from a pair of rows (null: the pair has no value). */
    static final Map<String, ToDoubleFunction<MatchRow>> METRICS = new LinkedHashMap<>();

    static {
        METRICS.put("goals_for", r -> r.goalsFor());
        METRICS.put("goals_against", r -> r.goalsAgainst());
        METRICS.put("goal_diff", r -> r.goalDiff());
        METRICS.put("wins", r -> r.result().equals("W") ? 1 : 0);
        METRICS.put("points", MatchRow::points);
        METRICS.put("passes_kicked", r -> r.passesKicked());
        METRICS.put("passes_completed", r -> r.passesCompleted());
        METRICS.put("pass_success_pct", MatchRow::passSuccessPct);
    }

    /** The rows of one team, by seed. */
    static List<MatchRow> rowsOf(String team, List<MatchRow> rows) {
        return rows.stream().filter(r -> r.team().equals(team)).sorted(Comparator.comparingLong(MatchRow::seed)).toList();
    }

    public static List<TeamTotals> totals(TournamentPlan plan, List<MatchRow> rows, List<FailedMatch> failures) {
        List<TeamTotals> out = new ArrayList<>();
        for (TeamSpec t : plan.teams()) {
            int failed = (int) failures.stream().filter(f -> f.team().equals(t.label())).count();
            out.add(TeamTotals.of(t.label(), rowsOf(t.label(), rows), failed));
        }
        return out;
    }

    /** The paired differences first minus second team, over the seeds both played; empty without two teams. */
    public static List<Difference> differences(TournamentPlan plan, List<MatchRow> rows) {
        if (!plan.comparison()) {
            return List.of();
        }
        Map<Long, MatchRow> b = new LinkedHashMap<>();
        rowsOf(plan.teams().get(1).label(), rows).forEach(r -> b.put(r.seed(), r));
        List<MatchRow[]> pairs = new ArrayList<>();
        for (MatchRow a : rowsOf(plan.teams().get(0).label(), rows)) {
            if (b.containsKey(a.seed())) {
                pairs.add(new MatchRow[] {a, b.get(a.seed())});
            }
        }
        List<Difference> out = new ArrayList<>();
        for (Map.Entry<String, ToDoubleFunction<MatchRow>> m : METRICS.entrySet()) {
            List<double[]> values = new ArrayList<>();
            for (MatchRow[] p : pairs) {
                double x = m.getValue().applyAsDouble(p[0]);
                double y = m.getValue().applyAsDouble(p[1]);
                if (!Double.isNaN(x) && !Double.isNaN(y)) {
                    values.add(new double[] {x, y});
                }
            }
            double[] xs = values.stream().mapToDouble(v -> v[0]).toArray();
            double[] ys = values.stream().mapToDouble(v -> v[1]).toArray();
            double[] d = values.stream().mapToDouble(v -> v[0] - v[1]).toArray();
            out.add(new Difference(m.getKey(), d.length, PairedComparison.mean(xs), PairedComparison.mean(ys),
                    PairedComparison.mean(d),
                    PairedComparison.bootstrapMean(d, BOOTSTRAP_RESAMPLES, BOOTSTRAP_SEED, LEVEL),
                    PairedComparison.wilcoxon(d)));
        }
        return out;
    }

    public static ObjectNode of(TournamentPlan plan, List<MatchRow> rows, List<FailedMatch> failures) {
        ObjectNode n = JsonNodeFactory.instance.objectNode();
        ObjectNode t = plan.describe();
        t.put("shard", plan.shard().toString()); // 1/1 for a whole tournament, also when merged from shards
        n.set("tournament", t);
        ArrayNode teams = n.putArray("teams");
        for (TeamTotals tt : totals(plan, rows, failures)) {
            ObjectNode j = tt.toJson();
            ArrayNode failedSeeds = j.putArray("failed_seeds");
            failures.stream().filter(f -> f.team().equals(tt.team())).mapToLong(FailedMatch::seed).sorted()
                    .forEach(failedSeeds::add);
            teams.add(j);
        }
        if (plan.comparison()) {
            ObjectNode c = n.putObject("comparison");
            c.put("a", plan.teams().get(0).label());
            c.put("b", plan.teams().get(1).label());
            c.put("difference", "a - b, per seed both played");
            c.put("test", "Wilcoxon signed-rank, normal approximation, zeros dropped, tie-corrected variance, "
                    + "continuity correction; two-sided p");
            c.put("ci", "paired bootstrap percentile interval of the mean difference, " + BOOTSTRAP_RESAMPLES
                    + " resamples, seed " + BOOTSTRAP_SEED);
            ArrayNode metrics = c.putArray("metrics");
            differences(plan, rows).forEach(d -> metrics.add(d.toJson()));
        }
        return n;
    }

    /** A rounded number, or null for none (JSON has no NaN). */
    static void put(ObjectNode n, String key, double v) {
        if (Double.isNaN(v) || Double.isInfinite(v)) {
            n.putNull(key);
        } else {
            n.put(key, Csv.round(v));
        }
    }
}
