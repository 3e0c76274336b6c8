package org.smas.fcl;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.List;
import java.util.Locale;

import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.Combinators;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;

/**
 * The analytic centroid against a brute-force midpoint integration (2·10⁵ cells) of the same
 * output set, for random piecewise-linear terms, degrees, activations and accumulations.
 */
class ExactCogPropertyTest {

    record Case(List<double[][]> terms, double[] levels, String act, String accu) {
    }

    @Provide
    Arbitrary<Case> cases() {
        Arbitrary<double[][]> term = Arbitraries.integers().between(2, 5).flatMap(n -> Combinators.combine(
                Arbitraries.doubles().between(0, 10).list().ofSize(n),
                Arbitraries.doubles().between(0, 1).list().ofSize(n)).as((xs, ys) -> {
                    double[] x = xs.stream().mapToDouble(Double::doubleValue).sorted().toArray();
                    double[] y = ys.stream().mapToDouble(Double::doubleValue).toArray();
                    return new double[][] {x, y};
                }));
        return Combinators.combine(term.list().ofMinSize(1).ofMaxSize(4),
                Arbitraries.doubles().between(0.05, 1).array(double[].class).ofSize(4),
                Arbitraries.of("MIN", "PROD"), Arbitraries.of("MAX", "SUM", "BSUM", "NSUM", "PROBOR"))
                .as(Case::new);
    }

    @Property(tries = 150)
    void exactCogEqualsFineNumericIntegration(@ForAll("cases") Case c) {
        int n = c.terms().size();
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
            double[][] t = c.terms().get(k);
            for (int i = 0; i < t[0].length; i++) {
                fcl.append(String.format(Locale.ROOT, " (%s, %s)", t[0][i], t[1][i]));
            }
            fcl.append(";\n");
        }
        fcl.append(" ACCU : ").append(c.accu()).append("; METHOD : COG; DEFAULT := -1; END_DEFUZZIFY\n");
        fcl.append("RULEBLOCK b ACT : ").append(c.act()).append(";\n");
        for (int k = 0; k < n; k++) {
            fcl.append(" RULE ").append(k).append(" : IF x").append(k).append(" IS r THEN y IS t").append(k).append(";\n");
        }
        fcl.append("END_RULEBLOCK\nEND_FUNCTION_BLOCK\n");
        CompiledBlock block = FuzzySystem.parse(fcl.toString(), "p.fcl").firstBlock();
        FuzzyEvaluator e = block.newEvaluator();
        for (int k = 0; k < n; k++) {
            e.setInput(k, c.levels()[k]);
        }
        e.evaluate();

        int cells = 200_000;
        double h = 10.0 / cells;
        double area = 0;
        double moment = 0;
        for (int i = 0; i < cells; i++) {
            double x = (i + 0.5) * h;
            double f = 0;
            for (int k = 0; k < n; k++) {
                double mu = pointsDegree(c.terms().get(k), x);
                double v = c.act().equals("MIN") ? Math.min(c.levels()[k], mu) : c.levels()[k] * mu;
                f = switch (c.accu()) {
                    case "MAX" -> Math.max(f, v);
                    case "SUM" -> f + v;
                    case "PROBOR" -> f + v - f * v;
                    default -> Math.min(1, f + v);
                };
            }
            area += f * h;
            moment += x * f * h;
        }
        if (area < 1e-6) {
            return; // (almost) empty set: the numeric centroid is meaningless
        }
        assertThat(e.output(0)).isCloseTo(moment / area, within(2e-5 + 1e-9 / area));
    }

    /** Linear interpolation between the points, end values held outside (written independently of the engine). */
    private static double pointsDegree(double[][] t, double x) {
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
