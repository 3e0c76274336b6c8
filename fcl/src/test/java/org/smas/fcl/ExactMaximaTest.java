package org.smas.fcl;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.TreeSet;

import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import net.jqwik.api.constraints.DoubleRange;

/**
 * Exact LM / RM / MM against computations written independently of the engine: closed forms for
 * clipped, scaled and two-plateau outputs, and, for random outputs under every activation and
 * accumulation, a direct evaluation of the output set at all its breakpoints.
 */
class ExactMaximaTest {

    /** Inputs x0..x(n−1), each with r := (0,0)(1,1), so that rule k fires at degree xk; rule k concludes y IS tk. */
    static CompiledBlock block(List<double[][]> terms, String act, String accu, String method) {
        int n = terms.size();
        StringBuilder fcl = new StringBuilder("FUNCTION_BLOCK p\nVAR_INPUT ");
        for (int k = 0; k < n; k++) {
            fcl.append("x").append(k).append(" : REAL; ");
        }
        fcl.append("END_VAR\nVAR_OUTPUT y : REAL; END_VAR\n");
        for (int k = 0; k < n; k++) {
            fcl.append("FUZZIFY x").append(k).append(" TERM r := (0, 0) (1, 1); END_FUZZIFY\n");
        }
        fcl.append("DEFUZZIFY y RANGE := (0 .. 10);\n");
        for (int k = 0; k < n; k++) {
            fcl.append(" TERM t").append(k).append(" :=");
            double[][] t = terms.get(k);
            for (int i = 0; i < t[0].length; i++) {
                fcl.append(String.format(Locale.ROOT, " (%s, %s)", t[0][i], t[1][i]));
            }
            fcl.append(";\n");
        }
        fcl.append(" METHOD : ").append(method).append("; DEFAULT := -1; END_DEFUZZIFY\n");
        fcl.append("RULEBLOCK b ACT : ").append(act).append("; ACCU : ").append(accu).append(";\n");
        for (int k = 0; k < n; k++) {
            fcl.append(" RULE ").append(k).append(" : IF x").append(k).append(" IS r THEN y IS t").append(k).append(";\n");
        }
        fcl.append("END_RULEBLOCK\nEND_FUNCTION_BLOCK\n");
        return FuzzySystem.parse(fcl.toString(), "p.fcl").firstBlock();
    }

    static double run(CompiledBlock b, CogMode mode, double... levels) {
        FuzzyEvaluator e = b.newEvaluator(mode);
        for (int k = 0; k < b.inputs().size(); k++) {
            e.setInput(k, levels[k]);
        }
        e.evaluate();
        return e.output(0);
    }

    private static double[][] triangle(double a, double b, double c) {
        return new double[][] {{a, b, c}, {0, 1, 0}};
    }

    private static double[][] trapezoid(double a, double b, double c, double d) {
        return new double[][] {{a, b, c, d}, {0, 1, 1, 0}};
    }

    // ---- closed forms ----

    @Property(tries = 200)
    void clippedTriangle(@ForAll @DoubleRange(min = 0.5, max = 3) double a, @ForAll @DoubleRange(min = 0.1, max = 3) double rise,
            @ForAll @DoubleRange(min = 0.1, max = 3) double fall, @ForAll @DoubleRange(min = 0.01, max = 0.99) double h) {
        double b = a + rise;
        double c = b + fall;
        List<double[][]> t = List.<double[][]>of(triangle(a, b, c));
        // MIN clips at h: the maximum set is [a + h·(b − a), c − h·(c − b)]
        double lm = a + h * (b - a);
        double rm = c - h * (c - b);
        assertThat(run(block(t, "MIN", "MAX", "LM"), CogMode.EXACT, h)).isCloseTo(lm, within(1e-9));
        assertThat(run(block(t, "MIN", "MAX", "RM"), CogMode.EXACT, h)).isCloseTo(rm, within(1e-9));
        assertThat(run(block(t, "MIN", "MAX", "MM"), CogMode.EXACT, h)).isCloseTo((lm + rm) / 2, within(1e-9));
        // PROD scales: the only maximum is the top b
        for (String m : new String[] {"LM", "RM", "MM"}) {
            assertThat(run(block(t, "PROD", "MAX", m), CogMode.EXACT, h)).isCloseTo(b, within(1e-9));
        }
    }

    @Property(tries = 200)
    void twoPlateausShareTheMaximum(@ForAll @DoubleRange(min = 0.2, max = 1) double w1, @ForAll @DoubleRange(min = 0, max = 1.5) double top1,
            @ForAll @DoubleRange(min = 0.2, max = 1.5) double gap, @ForAll @DoubleRange(min = 0, max = 1.5) double top2,
            @ForAll @DoubleRange(min = 0.05, max = 0.95) double h, @ForAll @DoubleRange(min = 0, max = 1) double lowFraction) {
        double a1 = 0.5;
        double b1 = a1 + w1;
        double c1 = b1 + top1;
        double d1 = c1 + w1;
        double a2 = d1 + gap;
        double b2 = a2 + 2 * w1;
        double c2 = b2 + top2;
        double d2 = c2 + w1 / 2;
        // third term, below the others: clipped at h·lowFraction < h
        List<double[][]> t = List.of(trapezoid(a1, b1, c1, d1), trapezoid(a2, b2, c2, d2), triangle(0.1, d1, 9.9));
        double s1 = a1 + h * (b1 - a1);
        double e1 = d1 - h * (d1 - c1);
        double s2 = a2 + h * (b2 - a2);
        double e2 = d2 - h * (d2 - c2);
        double low = h * lowFraction * 0.99;
        double mm = ((e1 - s1) * (s1 + e1) / 2 + (e2 - s2) * (s2 + e2) / 2) / ((e1 - s1) + (e2 - s2));
        for (String accu : new String[] {"MAX", "PROBOR"}) {
            if (accu.equals("PROBOR") && low > 0) {
                continue; // the low term would lift the plateaus by the probabilistic OR
            }
            assertThat(run(block(t, "MIN", accu, "LM"), CogMode.EXACT, h, h, low)).isCloseTo(s1, within(1e-9));
            assertThat(run(block(t, "MIN", accu, "RM"), CogMode.EXACT, h, h, low)).isCloseTo(e2, within(1e-9));
            assertThat(run(block(t, "MIN", accu, "MM"), CogMode.EXACT, h, h, low)).isCloseTo(mm, within(1e-9));
        }
        // jFuzzyLogic's sampled MM is the same centre of mass, within a few sampling steps (step 0.01)
        // (each plateau end is off by up to a step: the error grows as the plateaus shrink against their span)
        double step = 0.01;
        assertThat(run(block(t, "MIN", "MAX", "MM"), CogMode.JFL, h, h, low))
                .isCloseTo(mm, within(step * (1 + 2 * (e2 - s1) / ((e1 - s1) + (e2 - s2)))));
    }

    @Property(tries = 100)
    void scaledPlateausTieOnlyWhenEqual(@ForAll @DoubleRange(min = 0.1, max = 1) double h1, @ForAll @DoubleRange(min = 0.1, max = 1) double h2) {
        // PROD scales two trapezoids; the higher one alone is the maximum set, both when equal
        List<double[][]> t = List.of(trapezoid(1, 2, 3, 4), trapezoid(5, 5.5, 8, 9));
        double mm = h1 > h2 ? 2.5 : h2 > h1 ? 6.75 : (1 * 2.5 + 2.5 * 6.75) / 3.5;
        assertThat(run(block(t, "PROD", "MAX", "MM"), CogMode.EXACT, h1, h2)).isCloseTo(mm, within(1e-9));
        assertThat(run(block(t, "PROD", "MAX", "LM"), CogMode.EXACT, h1, h2)).isCloseTo(h1 >= h2 ? 2 : 5.5, within(1e-9));
        assertThat(run(block(t, "PROD", "MAX", "RM"), CogMode.EXACT, h1, h2)).isCloseTo(h2 >= h1 ? 8 : 3, within(1e-9));
    }

    @org.junit.jupiter.api.Test
    void theIssuesClippedCaseAndItsTwoPlateaus() {
        // a trapezoid (3,0)(4,1)(6,1)(7,0) clipped at 0.65: the rising edge reaches 0.65 at 3.65, not at the top 4
        List<double[][]> t = List.of(trapezoid(3, 4, 6, 7), trapezoid(8, 9, 9.5, 10));
        assertThat(run(block(t, "MIN", "MAX", "LM"), CogMode.EXACT, 0.65, 0.65)).isCloseTo(3.65, within(1e-12));
        assertThat(run(block(t, "MIN", "MAX", "RM"), CogMode.EXACT, 0.65, 0.65)).isCloseTo(9.675, within(1e-12));
        // plateaus [3.65, 6.35] (length 2.7) and [8.65, 9.675] (length 1.025): (2.7·5 + 1.025·9.1625) / 3.725
        double mm = (2.7 * 5 + 1.025 * 9.1625) / 3.725;
        assertThat(run(block(t, "MIN", "MAX", "MM"), CogMode.EXACT, 0.65, 0.65)).isCloseTo(mm, within(1e-12));
        // and the midpoint average (5 + 9.1625) / 2 it used to give is not it
        assertThat(Math.abs(mm - (5 + 9.1625) / 2)).isGreaterThan(0.1);
    }

    @org.junit.jupiter.api.Test
    void clippedLeftEdgeWithASecondTermOnEveryInterval() {
        // the trapezoid (3,0)(4,1)(6,1)(7,0) clipped at h with a flat term at h/3 under it everywhere:
        // two activated terms per interval, so the clip point is a computed cut; LM = 3 + h, RM = 7 − h
        List<double[][]> t = List.of(trapezoid(3, 4, 6, 7), new double[][] {{0, 10}, {0.3, 0.3}});
        for (int i = 1; i < 100; i++) {
            double h = i / 100.0;
            assertThat(run(block(t, "MIN", "MAX", "LM"), CogMode.EXACT, h, h / 3)).as("h=" + h).isCloseTo(3 + h, within(1e-12));
            assertThat(run(block(t, "MIN", "MAX", "RM"), CogMode.EXACT, h, h / 3)).as("h=" + h).isCloseTo(7 - h, within(1e-12));
            assertThat(run(block(t, "MIN", "MAX", "MM"), CogMode.EXACT, h, h / 3)).as("h=" + h).isCloseTo(5, within(1e-12));
        }
    }

    @org.junit.jupiter.api.Test
    void aProbabilisticOrPlateauThatRoundingMakesCurvedStillCounts() {
        // found by maximaMatchADirectEvaluation: two terms clipped at 0.2 give 0.36 on [0.7, 8.25] under PROBOR;
        // on [1.25, 8.25] the first term's computed clip value differs from 0.2 in the last bit, so that piece is
        // stored as a polynomial, and MM once counted only the plateau [0.7, 1.25] (0.975)
        List<double[][]> t = List.of(new double[][] {{1.25, 10}, {1, 0}},
                new double[][] {{0, 0.25, 0.5, 0.75, 8.25}, {0, 0, 0, 0.25, 0.25}});
        assertThat(run(block(t, "MIN", "PROBOR", "LM"), CogMode.EXACT, 0.2, 0.2)).isCloseTo(0.7, within(1e-9));
        assertThat(run(block(t, "MIN", "PROBOR", "RM"), CogMode.EXACT, 0.2, 0.2)).isCloseTo(8.25, within(1e-9));
        assertThat(run(block(t, "MIN", "PROBOR", "MM"), CogMode.EXACT, 0.2, 0.2)).isCloseTo(4.475, within(1e-9));
    }

    // ---- random outputs against a direct evaluation at the breakpoints ----

    record Case(List<double[][]> terms, double[] levels, String act, String accu) {
        @Override
        public String toString() {
            StringBuilder sb = new StringBuilder(act + "/" + accu + " levels " + java.util.Arrays.toString(levels));
            for (double[][] t : terms) {
                sb.append(" [");
                for (int i = 0; i < t[0].length; i++) {
                    sb.append("(").append(t[0][i]).append(",").append(t[1][i]).append(")");
                }
                sb.append("]");
            }
            return sb.toString();
        }
    }

    @Provide
    Arbitrary<Case> cases() {
        // coarse coordinates so that plateaus and ties happen often
        Arbitrary<Double> x = Arbitraries.integers().between(0, 40).map(i -> i / 4.0);
        Arbitrary<Double> y = Arbitraries.of(0.0, 0.25, 0.5, 0.75, 1.0, 0.3, 0.9);
        Arbitrary<double[][]> term = Arbitraries.integers().between(2, 5).flatMap(n -> Combinators.combine(
                x.list().uniqueElements().ofSize(n), y.list().ofSize(n)).as((xs, ys) -> {
                    double[] px = xs.stream().mapToDouble(Double::doubleValue).sorted().toArray();
                    double[] py = ys.stream().mapToDouble(Double::doubleValue).toArray();
                    return new double[][] {px, py};
                }));
        Arbitrary<Double> level = Arbitraries.of(0.2, 0.5, 0.8, 1.0, 0.35, 0.65);
        return Combinators.combine(term.list().ofMinSize(1).ofMaxSize(4), level.array(double[].class).ofSize(4),
                Arbitraries.of("MIN", "PROD"), Arbitraries.of("MAX", "SUM", "BSUM", "NSUM", "PROBOR")).as(Case::new);
    }

    @Property(tries = 300)
    void maximaMatchADirectEvaluation(@ForAll("cases") Case c) {
        Reference ref = new Reference(c);
        if (!(ref.top > 1e-9)) {
            return; // empty set: DEFAULT
        }
        double lm = run(block(c.terms(), c.act(), c.accu(), "LM"), CogMode.EXACT, c.levels());
        double rm = run(block(c.terms(), c.act(), c.accu(), "RM"), CogMode.EXACT, c.levels());
        double mm = run(block(c.terms(), c.act(), c.accu(), "MM"), CogMode.EXACT, c.levels());
        assertThat(lm).isCloseTo(ref.lm, within(1e-9));
        assertThat(rm).isCloseTo(ref.rm, within(1e-9));
        assertThat(mm).isCloseTo(ref.mm, within(1e-9));
        // the order property, and LM, RM in the maximum set (MM may fall in a gap between plateaus)
        assertThat(lm).isLessThanOrEqualTo(mm + 1e-12);
        assertThat(mm).isLessThanOrEqualTo(rm + 1e-12);
        assertThat(ref.f(lm)).isCloseTo(ref.top, within(1e-9));
        assertThat(ref.f(rm)).isCloseTo(ref.top, within(1e-9));
    }

    @Property(tries = 200)
    void centreOfAreaHalvesTheArea(@ForAll("cases") Case c) {
        Reference ref = new Reference(c);
        double total = ref.integral(0, 10);
        if (total < 1e-6) {
            return;
        }
        double coa = run(block(c.terms(), c.act(), c.accu(), "COA"), CogMode.EXACT, c.levels());
        assertThat(ref.integral(0, coa)).isCloseTo(total / 2, within(1e-6 * Math.max(1, total)));
    }

    /** The output set evaluated pointwise (interpolation written here, not the engine's), its breakpoints and maximum set. */
    static final class Reference {
        final Case c;
        final double top;
        double lm;
        double rm;
        double mm;

        Reference(Case c) {
            this.c = c;
            TreeSet<Double> bp = new TreeSet<>();
            bp.add(0.0);
            bp.add(10.0);
            for (int k = 0; k < c.terms().size(); k++) {
                double[][] t = c.terms().get(k);
                for (int i = 0; i < t[0].length; i++) {
                    bp.add(t[0][i]);
                    if (i > 0 && c.act().equals("MIN")) { // where segment i−1..i crosses the level
                        double l = c.levels()[k];
                        double y0 = t[1][i - 1];
                        double y1 = t[1][i];
                        if ((y0 - l) * (y1 - l) < 0) {
                            bp.add(t[0][i - 1] + (l - y0) / (y1 - y0) * (t[0][i] - t[0][i - 1]));
                        }
                    }
                }
            }
            // MAX: crossings of the activated terms; BSUM/NSUM: crossings of 1 — found by bisection on each gap
            List<Double> base = new ArrayList<>(bp);
            for (int i = 0; i + 1 < base.size(); i++) {
                addCrossings(bp, base.get(i), base.get(i + 1));
            }
            List<Double> xs = new ArrayList<>(bp);
            double best = 0;
            for (double x : xs) {
                best = Math.max(best, f(x));
            }
            top = best;
            double thr = top * (1 - 1e-10);
            lm = Double.NaN;
            double len = 0;
            double w = 0;
            double ps = 0;
            int pn = 0;
            for (int i = 0; i < xs.size(); i++) {
                double x = xs.get(i);
                if (f(x) >= thr) {
                    if (Double.isNaN(lm)) {
                        lm = x;
                    }
                    rm = x;
                    ps += x;
                    pn++;
                    if (i + 1 < xs.size()) {
                        double x1 = xs.get(i + 1);
                        if (f(x1) >= thr && f((x + x1) / 2) >= thr) {
                            len += x1 - x;
                            w += (x1 - x) * (x + x1) / 2;
                        }
                    }
                }
            }
            mm = len > 0 ? w / len : ps / pn;
        }

        private void addCrossings(TreeSet<Double> bp, double a, double b) {
            int n = c.terms().size();
            if (c.accu().equals("MAX")) {
                for (int k = 0; k < n; k++) {
                    for (int l = k + 1; l < n; l++) {
                        int kk = k;
                        int ll = l;
                        root(bp, a, b, x -> act(kk, x) - act(ll, x));
                    }
                }
            } else if (c.accu().equals("BSUM") || c.accu().equals("NSUM")) {
                root(bp, a, b, x -> {
                    double s = 0;
                    for (int k = 0; k < n; k++) {
                        s += act(k, x);
                    }
                    return s - 1;
                });
            }
        }

        private static void root(TreeSet<Double> bp, double a, double b, java.util.function.DoubleUnaryOperator g) {
            double ga = g.applyAsDouble(a + (b - a) * 1e-13);
            double gb = g.applyAsDouble(b - (b - a) * 1e-13);
            if (!(ga * gb < 0)) {
                return;
            }
            double lo = a;
            double hi = b;
            for (int i = 0; i < 200; i++) {
                double m = (lo + hi) / 2;
                if (m <= lo || m >= hi) {
                    break;
                }
                if ((g.applyAsDouble(m) < 0) == (ga < 0)) {
                    lo = m;
                } else {
                    hi = m;
                }
            }
            bp.add((lo + hi) / 2);
        }

        double act(int k, double x) {
            double mu = degree(c.terms().get(k), x);
            double l = c.levels()[k];
            return c.act().equals("MIN") ? Math.min(l, mu) : l * mu;
        }

        double f(double x) {
            double acc = 0;
            for (int k = 0; k < c.terms().size(); k++) {
                double v = act(k, x);
                acc = switch (c.accu()) {
                    case "MAX" -> Math.max(acc, v);
                    case "SUM" -> acc + v;
                    case "PROBOR" -> 1 - (1 - acc) * (1 - v);
                    default -> Math.min(1, acc + v);
                };
            }
            return acc;
        }

        /** Simpson on 20 000 cells (f is smooth between breakpoints; error far below the 1e-6 asked). */
        double integral(double a, double b) {
            int n = 20_000;
            double h = (b - a) / n;
            double s = 0;
            for (int i = 0; i < n; i++) {
                double x0 = a + i * h;
                s += (f(x0) + 4 * f(x0 + h / 2) + f(x0 + h)) * h / 6;
            }
            return s;
        }

        /** Point-list membership, end values held; a vertical step takes the right value at its x. */
        static double degree(double[][] t, double x) {
            double[] px = t[0];
            double[] py = t[1];
            if (x <= px[0]) {
                return py[0];
            }
            for (int i = 1; i < px.length; i++) {
                if (x <= px[i]) {
                    double w = px[i] - px[i - 1];
                    return w == 0 ? py[i] : py[i - 1] + (py[i] - py[i - 1]) * (x - px[i - 1]) / w;
                }
            }
            return py[px.length - 1];
        }
    }
}
