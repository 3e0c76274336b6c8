package org.smas.match.tournament;

import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Locale;
import org.smas.protocol.Side;
import org.smas.match.summary.JsonFiles;
import org.smas.match.targets.Target;
import org.smas.match.targets.Targets;

/**
 * A tournament's files in its output folder: {@code matches.csv} (one row per match), {@code aggregate.json}
 * (the totals and the comparison), {@code failures.json}, {@code tournament.md} (the tables) and the plots
 * {@code goals.png}, {@code passes.png}, {@code results.png}. All of it follows from the plan, the rows
 * and the failures alone, so a merged set of shards writes the same files as one run.
 */
final class TournamentReport {
    public static final String CSV = "matches.csv";
    public static final String AGGREGATE = "aggregate.json";
    public static final String FAILURES = "failures.json";
    public static final String MARKDOWN = "tournament.md";

    private TournamentReport() {
    }

    public static void write(Path out, TournamentPlan plan, List<MatchRow> rows, List<FailedMatch> failures)
            throws IOException {
        Files.createDirectories(out);
        List<FailedMatch> fails = sortedFailures(plan, failures);
        Files.writeString(out.resolve(CSV), csv(plan, rows, fails));
        JsonFiles.write(out.resolve(AGGREGATE), Aggregate.of(plan, rows, fails));
        ArrayNode f = JsonNodeFactory.instance.arrayNode();
        fails.forEach(x -> f.add(x.toJson()));
        JsonFiles.write(out.resolve(FAILURES), f);
        Files.writeString(out.resolve(MARKDOWN), markdown(plan, rows, fails));
        List<Aggregate.TeamTotals> totals = Aggregate.totals(plan, rows, fails);
        TournamentPlots.goals(totals, rows, out.resolve("goals.png"));
        TournamentPlots.passOutcomes(totals, out.resolve("passes.png"));
        TournamentPlots.results(totals, out.resolve("results.png"));
    }

    static List<FailedMatch> sortedFailures(TournamentPlan plan, List<FailedMatch> failures) {
        List<String> order = plan.teams().stream().map(TeamSpec::label).toList();
        return failures.stream().sorted(Comparator.<FailedMatch>comparingInt(x -> order.indexOf(x.team()))
                .thenComparingLong(FailedMatch::seed)).toList();
    }

    /** Every match, played or failed, in order of team and seed. */
    public static String csv(TournamentPlan plan, List<MatchRow> rows, List<FailedMatch> failures) {
        StringBuilder b = new StringBuilder(String.join(",", MatchRow.CSV_COLUMNS)).append('\n');
        for (TeamSpec t : plan.teams()) {
            record Line(long seed, String text) {
            }
            List<Line> lines = new ArrayList<>();
            Aggregate.rowsOf(t.label(), rows).forEach(r -> lines.add(new Line(r.seed(), r.csv())));
            failures.stream().filter(x -> x.team().equals(t.label())).forEach(x -> lines.add(new Line(x.seed(),
                    plan.side() == Side.WEST
                            ? MatchRow.failedCsv(t.label(), x.seed(), t.west().label(), plan.opponent())
                            : MatchRow.failedCsv(t.label(), x.seed(), plan.opponent(), t.west().label()))));
            lines.stream().sorted(Comparator.comparingLong(Line::seed)).forEach(l -> b.append(l.text()).append('\n'));
        }
        return b.toString();
    }

    public static String markdown(TournamentPlan plan, List<MatchRow> rows, List<FailedMatch> failures) {
        StringBuilder b = new StringBuilder("# Tournament\n\n");
        b.append(String.format(Locale.ROOT, "Seeds %s%s, %s simulated minutes per match, %s: %s, engine: %s.%n%n",
                plan.seeds(), plan.shard().whole() ? "" : " (shard " + plan.shard() + ": every " + plan.shard().count()
                        + "th seed from the " + plan.shard().index() + "th)", Csv.number(plan.minutes()),
                plan.side() == Side.WEST ? "east" : "west (the teams play east)", plan.opponent(),
                plan.engine().label()));
        b.append("| team | matches | failed | W | D | L | win % | goals for | against | per match (for – against) | passes kicked "
                + "| completed | success % | goalie swaps |\n");
        b.append("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
        for (Aggregate.TeamTotals t : Aggregate.totals(plan, rows, failures)) {
            b.append(String.format(Locale.ROOT, "| %s | %d | %d | %d | %d | %d | %s | %d | %d | %s – %s | %d | %d | %s | %d |%n",
                    md(t.team()), t.matches(), t.failed(), t.wins(), t.draws(), t.losses(), num(t.winPct(), 1),
                    t.goalsFor(), t.goalsAgainst(), num(t.perMatch(t.goalsFor()), 2),
                    num(t.perMatch(t.goalsAgainst()), 2), t.passesKicked(), t.passesCompleted(),
                    num(t.passSuccessPct(), 1), t.goalieSwaps()));
        }
        b.append(targets(plan.opponent(), Aggregate.totals(plan, rows, failures)));
        if (plan.comparison()) {
            String a = plan.teams().get(0).label();
            String bb = plan.teams().get(1).label();
            b.append(String.format("%n## %s vs %s%n%n", md(a), md(bb)));
            b.append("Per seed both played, difference = `" + md(a) + "` minus `" + md(bb) + "`. Test: Wilcoxon "
                    + "signed-rank (normal approximation, zero differences dropped, tie-corrected, continuity "
                    + "correction), two-sided p. 95 % CI: paired bootstrap percentile interval of the mean "
                    + "difference (" + Aggregate.BOOTSTRAP_RESAMPLES + " resamples, seed " + Aggregate.BOOTSTRAP_SEED
                    + "). With fewer than about 10 non-zero differences read p loosely.\n\n");
            b.append("| metric | pairs | mean a | mean b | mean diff | 95 % CI | W+ | W− | z | p |\n");
            b.append("|---|---:|---:|---:|---:|---|---:|---:|---:|---:|\n");
            for (Aggregate.Difference d : Aggregate.differences(plan, rows)) {
                String ci = d.ci() == null ? "–" : "[" + num(d.ci().low(), 3) + ", " + num(d.ci().high(), 3) + "]";
                b.append(String.format(Locale.ROOT, "| %s | %d | %s | %s | %s | %s | %s | %s | %s | %s |%n",
                        d.metric(), d.pairs(), num(d.meanA(), 3), num(d.meanB(), 3), num(d.meanDiff(), 3), ci,
                        num(d.wilcoxon().wPlus(), 1), num(d.wilcoxon().wMinus(), 1), num(d.wilcoxon().z(), 3),
                        num(d.wilcoxon().p(), 4)));
            }
        }
        if (!failures.isEmpty()) {
            b.append("\n## Failed matches\n\n");
            for (FailedMatch f : failures) {
                b.append("- ").append(md(f.team())).append(" seed ").append(f.seed()).append(": ")
                        .append(md(f.reason())).append('\n');
            }
        }
        b.append("\nFiles: `matches.csv`, `aggregate.json`, `matches/`, `goals.png`, `passes.png`, `results.png`.\n");
        return b.toString();
    }

    /** The design's figures a tournament measures (docs/DESIGN.md §7), judged for every team. */
    static String targets(String east, List<Aggregate.TeamTotals> totals) {
        StringBuilder b = new StringBuilder();
        b.append(String.format(Locale.ROOT, "%n## Targets%n%nThe project's targets for a coached team against DMod "
                + "(east here: %s), judged from the table above.%n%n", east));
        b.append("| team | win % (" + Targets.WINS.text() + ") | pass success % (" + Targets.PASS_SUCCESS.text()
                + ") | goals for ÷ against (" + Targets.GOAL_RATIO.text() + ") |\n");
        b.append("|---|---|---|---|\n");
        for (Aggregate.TeamTotals t : totals) {
            double ratio = goalRatio(t);
            b.append("| ").append(md(t.team())).append(" | ").append(judged(num(t.winPct(), 1), Targets.WINS,
                    t.winPct())).append(" | ").append(judged(num(t.passSuccessPct(), 1), Targets.PASS_SUCCESS,
                    t.passSuccessPct())).append(" | ").append(judged(Double.isInfinite(ratio) ? "∞" : num(ratio, 2),
                    Targets.GOAL_RATIO, ratio)).append(" |\n");
        }
        return b.toString();
    }

    private static String judged(String figure, Target target, double value) {
        return figure + " **" + target.verdict(value) + "**";
    }

    /** Goals for ÷ against over the played matches: ∞ when only we scored, NaN when nothing was played or scored. */
    static double goalRatio(Aggregate.TeamTotals t) {
        if (t.matches() == 0 || t.goalsFor() + t.goalsAgainst() == 0) {
            return Double.NaN;
        }
        return t.goalsAgainst() == 0 ? Double.POSITIVE_INFINITY : (double) t.goalsFor() / t.goalsAgainst();
    }

    private static String num(double v, int digits) {
        return Double.isNaN(v) ? "–" : String.format(Locale.ROOT, "%." + digits + "f", v);
    }

    private static String md(String s) {
        return s.replace("|", "\\|");
    }
}
