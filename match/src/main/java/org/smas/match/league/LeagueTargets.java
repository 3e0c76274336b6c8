package org.smas.match.league;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.TreeMap;
import org.smas.match.targets.Target;
import org.smas.match.tournament.PairedComparison;

/**
 * The targets for a league with the coached team (the first team of kind {@code coached}), judged
 * where they apply: it finishes first; it wins ≥ 75 % of its matches against every other team on each side; it
 * beats the uncoached baseline's goal difference against each opponent (paired by seed and side, Wilcoxon
 * p &lt; 0.01); it plays as well east as west (paired by seed, the mirrored difference not significant at 5 %).
 */
final class LeagueTargets {
    static final Target WINS_EACH_SIDE = new Target("coached wins against every other team on each side, lowest",
            75, " %", Target.Direction.AT_LEAST);
    static final double BASELINE_P = 0.01;
    static final double MIRROR_P = 0.05;

    private LeagueTargets() {
    }

    /** One judged target: what, the figure as text, and the verdict ({@code met}, {@code missed}, {@code no figure}). */
    record Verdict(String what, String figure, String verdict) {
    }

    static List<Verdict> judge(LeaguePlan plan, List<Played> played, List<Standings.Row> table) {
        List<Verdict> out = new ArrayList<>();
        Optional<LeagueTeam> coached = plan.teams().stream().filter(t -> t.kind().equals("coached")).findFirst();
        if (coached.isEmpty()) {
            return out;
        }
        LeagueTeam c = coached.get();
        boolean first = !table.isEmpty() && table.get(0).team().equals(c.label());
        out.add(new Verdict(c.label() + " finishes first", table.isEmpty() ? "-" : "first: " + table.get(0).team(),
                table.isEmpty() ? "no figure" : first ? "met" : "missed"));
        out.add(winsEachSide(plan, c, played));
        plan.teams().stream().filter(t -> t.label().equals("baseline")).findFirst()
                .ifPresent(b -> out.addAll(overBaseline(plan, c, b, played)));
        if (plan.bothSides()) {
            for (LeagueTeam o : plan.teams()) {
                if (!o.equals(c)) {
                    out.add(mirrored(c, o, played));
                }
            }
        }
        return out;
    }

    private static Verdict winsEachSide(LeaguePlan plan, LeagueTeam c, List<Played> played) {
        double lowest = Double.NaN;
        String where = "-";
        int unplayed = 0;
        for (LeagueTeam o : plan.teams()) {
            if (o.equals(c)) {
                continue;
            }
            HeadToHead.Cell cell = HeadToHead.cell(c, o, played);
            for (Map.Entry<String, Standings.Record> side : Map.of("west", cell.west(), "east", cell.east()).entrySet()
                    .stream().sorted(Map.Entry.comparingByKey()).toList()) {
                double pct = side.getValue().winPct();
                unplayed += Double.isNaN(pct) ? 1 : 0;
                if (!Double.isNaN(pct) && (Double.isNaN(lowest) || pct < lowest)) {
                    lowest = pct;
                    where = String.format(Locale.ROOT, "%.1f %% against %s, %s", pct, o.label(), side.getKey());
                }
            }
        }
        // an opponent and side never played cannot meet the target
        double figure = unplayed > 0 ? Double.NaN : lowest;
        return new Verdict(WINS_EACH_SIDE.what() + " " + WINS_EACH_SIDE.text(),
                unplayed > 0 ? where + "; " + unplayed + " opponent-sides not played" : where,
                WINS_EACH_SIDE.verdict(figure));
    }

    /** Coached minus baseline goal difference against each third team, paired by seed and side. */
    private static List<Verdict> overBaseline(LeaguePlan plan, LeagueTeam c, LeagueTeam b, List<Played> played) {
        List<Verdict> out = new ArrayList<>();
        Map<String, Integer> coachedGd = goalDiffs(c, played);
        Map<String, Integer> baselineGd = goalDiffs(b, played);
        for (LeagueTeam o : plan.teams()) {
            if (o.equals(c) || o.equals(b)) {
                continue;
            }
            List<Double> diffs = new ArrayList<>();
            for (Map.Entry<String, Integer> e : coachedGd.entrySet()) {
                if (e.getKey().startsWith(o.label() + "|") && baselineGd.containsKey(e.getKey())) {
                    diffs.add((double) (e.getValue() - baselineGd.get(e.getKey())));
                }
            }
            out.add(paired(c.label() + " − baseline goal difference against " + o.label() + " > 0, p < "
                    + BASELINE_P, diffs, true));
        }
        return out;
    }

    /** West minus east goal difference of the coached team against one opponent, paired by seed. */
    private static Verdict mirrored(LeagueTeam c, LeagueTeam o, List<Played> played) {
        Map<Long, Integer> west = new TreeMap<>();
        Map<Long, Integer> east = new TreeMap<>();
        for (Played p : played) {
            if (p.fixture().west().equals(c) && p.fixture().east().equals(o)) {
                west.put(p.fixture().seed(), p.goalsOf(c) - p.goalsAgainst(c));
            } else if (p.fixture().east().equals(c) && p.fixture().west().equals(o)) {
                east.put(p.fixture().seed(), p.goalsOf(c) - p.goalsAgainst(c));
            }
        }
        List<Double> diffs = new ArrayList<>();
        west.forEach((seed, gd) -> {
            if (east.containsKey(seed)) {
                diffs.add((double) (gd - east.get(seed)));
            }
        });
        return paired(c.label() + " west − east goal difference against " + o.label() + " not significant (p ≥ "
                + MIRROR_P + ")", diffs, false);
    }

    /** {@code opponent|seed|side} → the team's goal difference in that match. */
    private static Map<String, Integer> goalDiffs(LeagueTeam t, List<Played> played) {
        Map<String, Integer> out = new TreeMap<>();
        for (Played p : played) {
            if (p.involves(t)) {
                boolean west = p.fixture().west().equals(t);
                LeagueTeam o = west ? p.fixture().east() : p.fixture().west();
                out.put(o.label() + "|" + p.fixture().seed() + "|" + (west ? "west" : "east"),
                        p.goalsOf(t) - p.goalsAgainst(t));
            }
        }
        return out;
    }

    /** Better: mean > 0 and p below the baseline threshold; else: p at or above the mirror threshold. */
    private static Verdict paired(String what, List<Double> diffs, boolean better) {
        if (diffs.isEmpty()) {
            return new Verdict(what, "no pairs", "no figure");
        }
        double[] d = diffs.stream().mapToDouble(Double::doubleValue).toArray();
        double mean = PairedComparison.mean(d);
        double p = PairedComparison.wilcoxon(d).p();
        boolean met = better ? mean > 0 && p < BASELINE_P : p >= MIRROR_P;
        return new Verdict(what, String.format(Locale.ROOT, "mean %+.3f, Wilcoxon p %.4f (%d pairs)", mean, p,
                d.length), met ? "met" : "missed");
    }
}
