package org.smas.fcl;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.smas.fcl.membership.Gaussian;
import org.smas.fcl.membership.PiecewiseLinear;
import org.smas.fcl.membership.Singleton;
import org.smas.fcl.membership.Trapezoid;
import org.smas.fcl.membership.Triangle;

/** Evaluation semantics; every expected value below is worked out by hand in the comments. */
class SemanticsTest {

    /** Inputs x1..x3 with the term r := (0,0)(1,1) (so μ = x on [0,1]); one output y; rules given. */
    private static CompiledBlock threeInputs(String ruleBlockBody, String defuzzify) {
        return FuzzySystem.parse("""
                FUNCTION_BLOCK t
                VAR_INPUT x1 : REAL; x2 : REAL; x3 : REAL; END_VAR
                VAR_OUTPUT y : REAL; END_VAR
                FUZZIFY x1 TERM r := (0, 0) (1, 1); END_FUZZIFY
                FUZZIFY x2 TERM r := (0, 0) (1, 1); END_FUZZIFY
                FUZZIFY x3 TERM r := (0, 0) (1, 1); END_FUZZIFY
                DEFUZZIFY y %s END_DEFUZZIFY
                RULEBLOCK b %s END_RULEBLOCK
                END_FUNCTION_BLOCK
                """.formatted(defuzzify, ruleBlockBody), "t.fcl").firstBlock();
    }

    private static final String Y = "TERM a := trian 0 10 20; ACCU : MAX; METHOD : COG; DEFAULT := -1;";

    private static double[] degrees(String ruleBlockBody, double x1, double x2, double x3) {
        CompiledBlock b = threeInputs(ruleBlockBody, Y);
        FuzzyEvaluator e = b.newEvaluator();
        e.setInput(0, x1);
        e.setInput(1, x2);
        e.setInput(2, x3);
        e.evaluate();
        double[] d = new double[b.rules().size()];
        for (int r = 0; r < d.length; r++) {
            d[r] = e.ruleDegree(r);
        }
        return d;
    }

    @ParameterizedTest(name = "{0}")
    @CsvSource({
        // pair line,   AND of 0.6 and 0.5, OR of 0.6 and 0.5
        "AND : MIN;,    0.5, 0.6",
        "AND : PROD;,   0.3, 0.8",
        "AND : BDIF;,   0.1, 1.0",
        "OR : MAX;,     0.5, 0.6",
        "OR : ASUM;,    0.3, 0.8",
        "OR : BSUM;,    0.1, 1.0",
        "'AND : MIN; OR : ASUM;', 0.3, 0.8", // the last line picks the pair for both
        // drastic: neither degree is 1 (AND → 0) nor 0 (OR → 1)
        "AND : DMIN;,   0.0, 1.0",
        "OR : DMAX;,    0.0, 1.0",
        // nilpotent: 0.6 + 0.5 > 1, so AND = min = 0.5 and OR = 1
        "AND : NIPMIN;, 0.5, 1.0",
        "OR : NIPMAX;,  0.5, 1.0",
        // Hamacher product 0.3 / (1.1 − 0.3) = 0.375; Einstein sum 1.1 / 1.3
        "AND : HAMACHER;, 0.375, 0.8461538461538461",
        "OR : EINSTEIN;,  0.375, 0.8461538461538461",
    })
    void connectivePairs(String line, double and, double or) {
        double[] d = degrees(line + " RULE 1 : IF x1 IS r AND x2 IS r THEN y IS a; "
                + "RULE 2 : IF x1 IS r OR x2 IS r THEN y IS a;", 0.6, 0.5, 0);
        assertThat(d[0]).isCloseTo(and, within(1e-12));
        assertThat(d[1]).isCloseTo(or, within(1e-12));
    }

    @Test
    void notParenthesesPrecedenceAndWeights() {
        double[] d = degrees("""
                RULE 1 : IF x1 IS NOT r THEN y IS a;
                RULE 2 : IF NOT (x1 IS r AND x2 IS r) THEN y IS a;
                RULE 3 : IF x1 IS r OR x2 IS r AND x3 IS r THEN y IS a;
                RULE 4 : IF x1 IS r OR (x2 IS r AND x3 IS r) THEN y IS a;
                RULE 5 : IF x1 IS r THEN y IS a WITH 0.5;
                RULE 6 : IF NOT NOT x3 IS r THEN y IS a;
                """, 0.6, 0.5, 0.2);
        assertThat(d[0]).isCloseTo(0.4, within(1e-12)); // 1 − 0.6
        assertThat(d[1]).isCloseTo(0.5, within(1e-12)); // 1 − min(0.6, 0.5)
        assertThat(d[2]).isCloseTo(0.2, within(1e-12)); // left to right: min(max(0.6, 0.5), 0.2)
        assertThat(d[3]).isCloseTo(0.6, within(1e-12)); // max(0.6, min(0.5, 0.2))
        assertThat(d[4]).isCloseTo(0.3, within(1e-12)); // 0.6 · 0.5
        assertThat(d[5]).isCloseTo(0.2, within(1e-12));
    }

    @Test
    void termsKeepTheirEndValuesButTrianAndTrapeAreZeroOutside() {
        PiecewiseLinear veryFar = new PiecewiseLinear(new double[] {9, 12}, new double[] {0, 1});
        PiecewiseLinear veryClose = new PiecewiseLinear(new double[] {0, 2, 4}, new double[] {1, 1, 0});
        assertThat(veryFar.degree(12)).isEqualTo(1);
        assertThat(veryFar.degree(1e6)).isEqualTo(1);
        assertThat(veryFar.degree(10.5)).isEqualTo(0.5);
        assertThat(veryFar.degree(-3)).isEqualTo(0);
        assertThat(veryClose.degree(-5)).isEqualTo(1);
        assertThat(veryClose.degree(3)).isEqualTo(0.5);
        Triangle shoulder = new Triangle(0, 0, 2);
        assertThat(shoulder.degree(0)).isEqualTo(1);
        assertThat(shoulder.degree(-0.1)).isEqualTo(0);
        assertThat(shoulder.degree(1)).isEqualTo(0.5);
        Trapezoid t = new Trapezoid(0, 1, 2, 4);
        assertThat(t.degree(-1)).isEqualTo(0);
        assertThat(t.degree(0.25)).isEqualTo(0.25);
        assertThat(t.degree(1.5)).isEqualTo(1);
        assertThat(t.degree(3)).isEqualTo(0.5);
        assertThat(t.degree(5)).isEqualTo(0);
        assertThat(new Gaussian(5, 2).degree(7)).isCloseTo(Math.exp(-0.5), within(1e-15));
        assertThat(new Singleton(3).degree(3)).isEqualTo(1);
        assertThat(new Singleton(3).degree(3.0001)).isEqualTo(0);
    }

    /** x IS lo fires term down := (0,1)(10,0); x IS hi fires up := (10,0)(20,1); universe [0, 20]. */
    private static FuzzyEvaluator ramps(String accuActMethod, CogMode mode, String dflt) {
        return FuzzySystem.parse("""
                FUNCTION_BLOCK r
                VAR_INPUT x : REAL; END_VAR
                VAR_OUTPUT y : REAL; END_VAR
                FUZZIFY x TERM lo := (0, 1) (1, 0); TERM hi := (0, 0) (1, 1); TERM mid := trian 2 3 4; END_FUZZIFY
                DEFUZZIFY y TERM down := (0, 1) (10, 0); TERM up := (10, 0) (20, 1); %s END_DEFUZZIFY
                RULEBLOCK b %s
                  RULE 1 : IF x IS lo THEN y IS down;
                  RULE 2 : IF x IS hi THEN y IS up;
                END_RULEBLOCK
                END_FUNCTION_BLOCK
                """.formatted("METHOD : COG; " + dflt, accuActMethod), "r.fcl").firstBlock().newEvaluator(mode);
    }

    @Test
    void exactCentroidOfClippedAndScaledRamps() {
        FuzzyEvaluator min = ramps("ACCU : MAX; ACT : MIN;", CogMode.EXACT, "DEFAULT := 0;");
        min.setInput(0, 0);
        min.evaluate();
        assertThat(min.output(0)).isCloseTo(10.0 / 3, within(1e-12)); // right triangle on [0, 10]
        min.setInput(0, 0.5); // both at 0.5: the set is symmetric around 10
        min.evaluate();
        assertThat(min.output(0)).isCloseTo(10.0, within(1e-12));
        min.setInput(0, 0.25); // lo 0.75, hi 0.25
        min.evaluate();
        // down at 0.75: flat on [0, 2.5] (area 15/8, moment 75/32) + triangle 2.5..10 of height 0.75
        // (area 45/16, centroid 5, moment 225/16); up at 0.25: triangle 10..12.5 rising to 0.25
        // (area 5/16, centroid 35/3) + flat on [12.5, 20] (area 15/8, moment 0.25·(400 − 156.25)/2).
        double area = 15.0 / 8 + 45.0 / 16 + 5.0 / 16 + 15.0 / 8;
        double moment = 75.0 / 32 + 225.0 / 16 + 5.0 / 16 * 35 / 3 + 0.25 * (400 - 156.25) / 2;
        assertThat(min.output(0)).isCloseTo(moment / area, within(1e-12));

        FuzzyEvaluator prod = ramps("ACCU : MAX; ACT : PROD;", CogMode.EXACT, "DEFAULT := 0;");
        prod.setInput(0, 0.25);
        prod.evaluate();
        // scaled triangles keep their centroids: (0.75·5·10/3 + 0.25·5·50/3) / (0.75·5 + 0.25·5)
        assertThat(prod.output(0)).isCloseTo((0.75 * 10 / 3 + 0.25 * 50 / 3) / 1.0, within(1e-12));
    }

    @Test
    void accumulationMaxSumAndBoundedSum() {
        String text = """
                FUNCTION_BLOCK s
                VAR_INPUT x : REAL; END_VAR
                VAR_OUTPUT y : REAL; END_VAR
                FUZZIFY x TERM any := (0, 1); END_FUZZIFY
                DEFUZZIFY y TERM flat := (0, 1) (20, 1); TERM ramp := (10, 0) (20, 1); METHOD : COG; END_DEFUZZIFY
                RULEBLOCK b ACCU : %s; RULE 1 : IF x IS any THEN y IS flat; RULE 2 : IF x IS any THEN y IS ramp;
                END_RULEBLOCK
                END_FUNCTION_BLOCK
                """;
        // SUM: f = 1 on [0,10], 1 + (x−10)/10 on [10,20]: area 25, moment 200 + 250/3 → 34/3.
        // MAX and BSUM: f = 1 on [0, 20] → 10.
        double[] expected = {10, 34.0 / 3, 10};
        String[] accu = {"MAX", "SUM", "BSUM"};
        for (int i = 0; i < 3; i++) {
            FuzzyEvaluator e = FuzzySystem.parse(text.formatted(accu[i]), "s.fcl").firstBlock().newEvaluator();
            e.setInput(0, 0);
            e.evaluate();
            assertThat(e.output(0)).as(accu[i]).isCloseTo(expected[i], within(1e-12));
            FuzzyEvaluator j = FuzzySystem.parse(text.formatted(accu[i]), "s.fcl").firstBlock().newEvaluator(CogMode.JFL);
            j.setInput(0, 0);
            j.evaluate();
            assertThat(j.output(0)).as(accu[i] + " sampled").isCloseTo(expected[i], within(0.03));
        }
    }

    @Test
    void noFiringRuleGivesDefaultAndNcKeepsTheLastValue() {
        for (CogMode mode : CogMode.values()) {
            FuzzyEvaluator d = ramps("ACCU : MAX;", mode, "DEFAULT := 7.5;");
            d.setInput(0, 0);
            d.evaluate();
            assertThat(d.output(0)).isCloseTo(10.0 / 3, within(0.02));
            d.setInput(0, Double.NaN);
            d.evaluate();
            assertThat(d.output(0)).as("NaN input → DEFAULT").isEqualTo(7.5);

            FuzzyEvaluator nc = ramps("ACCU : MAX;", mode, "DEFAULT := NC;");
            nc.setInput(0, Double.NaN);
            nc.evaluate();
            assertThat(nc.output(0)).as("NC before anything fired").isNaN();
            nc.setInput(0, 1);
            nc.evaluate();
            double last = nc.output(0);
            assertThat(last).isCloseTo(50.0 / 3, within(0.02)); // up alone: centroid of the right triangle 10..20
            nc.setInput(0, Double.NaN);
            nc.evaluate();
            assertThat(nc.output(0)).isEqualTo(last);

            FuzzyEvaluator none = ramps("ACCU : MAX;", mode, "");
            none.setInput(0, 1);
            none.evaluate();
            double kept = none.output(0);
            none.setInput(0, Double.NaN);
            none.evaluate();
            assertThat(none.output(0)).as("no DEFAULT line behaves as NC").isEqualTo(kept);
        }
        // a block where no rule fires for a finite input
        CompiledBlock b = threeInputs("RULE 1 : IF x1 IS r THEN y IS a;", Y);
        FuzzyEvaluator e = b.newEvaluator();
        e.setInput(0, 0); // r(0) = 0: nothing fires
        e.evaluate();
        assertThat(e.output(0)).isEqualTo(-1);
    }

    private static FuzzyEvaluator maxima(String method, CogMode mode) {
        return FuzzySystem.parse("""
                FUNCTION_BLOCK m
                VAR_INPUT x : REAL; END_VAR
                VAR_OUTPUT y : REAL; END_VAR
                FUZZIFY x TERM any := (0, 1); TERM half := (0, 0.5); END_FUZZIFY
                DEFUZZIFY y TERM peak := (0, 0) (1, 1) (2, 0); TERM table := (6, 0) (8, 1) (10, 1) (12, 0);
                  TERM hill := (0, 0) (2, 1) (4, 1) (6, 0);
                  ACCU : MAX; METHOD : %s; DEFAULT := 0; END_DEFUZZIFY
                RULEBLOCK b
                  RULE 1 : IF x IS any THEN y IS peak;
                  RULE 2 : IF x IS any THEN y IS table;
                END_RULEBLOCK
                RULEBLOCK c
                  RULE 1 : IF x IS half THEN y IS hill;
                END_RULEBLOCK
                END_FUNCTION_BLOCK
                """.formatted(method), "m.fcl").firstBlock().newEvaluator(mode);
    }

    @ParameterizedTest
    @CsvSource({
        // peak at 1 (a plateau of width 0) and table's plateau [8, 10] reach 1; hill at 0.5 stays below
        // MM: centre of mass of the maximum set {1} ∪ [8, 10]; the lone peak has no length, so 9
        "MM, 9.0",
        "LM, 1.0",
        "RM, 10.0",
    })
    void maximaMethods(String method, double expected) {
        FuzzyEvaluator e = maxima(method, CogMode.EXACT);
        e.setInput(0, 0);
        e.evaluate();
        assertThat(e.output(0)).isCloseTo(expected, within(1e-12));
        FuzzyEvaluator j = maxima(method, CogMode.JFL);
        j.setInput(0, 0);
        j.evaluate();
        // sampled (step 12/1000): no sample hits the peak at 1, so only the plateau [8, 10] is maximal
        double sampled = method.equals("MM") ? 9.0 : method.equals("LM") ? 8.0 : 10.0;
        assertThat(j.output(0)).isCloseTo(sampled, within(0.012));
    }

    @Test
    void singletonsNeedCogsAndGiveTheWeightedMean() {
        CompiledBlock b = FuzzySystem.parse("""
                FUNCTION_BLOCK s
                VAR_INPUT x : REAL; END_VAR
                VAR_OUTPUT y : REAL; END_VAR
                FUZZIFY x TERM lo := (0, 1) (1, 0); TERM hi := (0, 0) (1, 1); END_FUZZIFY
                DEFUZZIFY y TERM ten := singleton 10; TERM twenty := 20; ACCU : MAX; METHOD : COGS; DEFAULT := 0;
                END_DEFUZZIFY
                RULEBLOCK b
                  RULE 1 : IF x IS lo THEN y IS ten;
                  RULE 2 : IF x IS hi THEN y IS twenty;
                  RULE 3 : IF x IS hi THEN y IS ten WITH 0.1;
                END_RULEBLOCK
                END_FUNCTION_BLOCK
                """, "s.fcl").firstBlock();
        for (CogMode mode : CogMode.values()) {
            FuzzyEvaluator e = b.newEvaluator(mode);
            e.setInput(0, 2.0 / 3); // lo 1/3, hi 2/3; ten = max(1/3, 2/3·0.1) = 1/3
            e.evaluate();
            assertThat(e.output(0)).isCloseTo((10.0 / 3 + 20 * 2.0 / 3) / 1.0, within(1e-12));
        }
    }

    @Test
    void rangeInDefuzzifyCutsTheOutputSet() {
        FuzzyEvaluator e = FuzzySystem.parse("""
                FUNCTION_BLOCK c
                VAR_INPUT x : REAL; END_VAR
                VAR_OUTPUT y : REAL; END_VAR
                FUZZIFY x TERM any := (0, 1); END_FUZZIFY
                DEFUZZIFY y TERM tri := (0, 0) (10, 1) (20, 0); RANGE := (0 .. 10); ACCU : MAX; METHOD : COG;
                END_DEFUZZIFY
                RULEBLOCK b RULE 1 : IF x IS any THEN y IS tri; END_RULEBLOCK
                END_FUNCTION_BLOCK
                """, "c.fcl").firstBlock().newEvaluator();
        e.setInput(0, 0);
        e.evaluate();
        assertThat(e.output(0)).isCloseTo(20.0 / 3, within(1e-12)); // the rising half only
    }

    private static FuzzyEvaluator oneTerm(String term, CogMode mode) {
        return FuzzySystem.parse("""
                FUNCTION_BLOCK o
                VAR_INPUT x : REAL; END_VAR
                VAR_OUTPUT y : REAL; END_VAR
                FUZZIFY x TERM r := (0, 0) (1, 1); END_FUZZIFY
                DEFUZZIFY y TERM t := %s; ACCU : MAX; METHOD : COG; DEFAULT := -1; END_DEFUZZIFY
                RULEBLOCK b RULE 1 : IF x IS r THEN y IS t; END_RULEBLOCK
                END_FUNCTION_BLOCK
                """.formatted(term), "o.fcl").firstBlock().newEvaluator(mode);
    }

    @Test
    void shoulderOutputTermsIntegrateTheirVerticalEdge() {
        // trape 0 0 2 4 is 1 on [0, 2] and falls to 0 at 4: area 2 + 1, moment 2 + 8/3 → 14/9
        FuzzyEvaluator e = oneTerm("trape 0 0 2 4", CogMode.EXACT);
        e.setInput(0, 1);
        e.evaluate();
        assertThat(e.output(0)).isCloseTo(14.0 / 9, within(1e-12));
        // clipped at 0.5: 0.5 on [0, 3], then down to 0 at 4: area 1.5 + 0.25, moment 2.25 + 0.25·10/3
        e.setInput(0, 0.5);
        e.evaluate();
        assertThat(e.output(0)).isCloseTo((2.25 + 0.25 * 10 / 3) / 1.75, within(1e-12));
        // trian 0 2 2 rises to 1 at 2 and drops vertically: centroid of a right triangle, 4/3
        FuzzyEvaluator t = oneTerm("trian 0 2 2", CogMode.EXACT);
        t.setInput(0, 1);
        t.evaluate();
        assertThat(t.output(0)).isCloseTo(4.0 / 3, within(1e-12));
    }

    @Test
    void curvedOutputTermsAreCloseToTheirCentroid() {
        for (CogMode mode : CogMode.values()) {
            FuzzyEvaluator g = oneTerm("gauss 5 1", mode); // universe 1..9, symmetric around 5
            g.setInput(0, 0.7);
            g.evaluate();
            assertThat(g.output(0)).as(mode.name()).isCloseTo(5.0, within(mode == CogMode.EXACT ? 1e-9 : 0.005));
        }
        // a sigmoid over its universe [c − 9/g, c + 9/g] = [-4.5, 4.5], clipped at 1: ∫x·s / ∫s, by symmetry
        // s(x) + s(−x) = 1, so ∫s = 4.5 and ∫x·s = ∫_0^4.5 x (2s(x) − 1) dx, evaluated with a fine midpoint sum
        double num = 0;
        int n = 200_000;
        double h = 4.5 / n;
        for (int i = 0; i < n; i++) {
            double x = (i + 0.5) * h;
            num += x * (2 / (1 + Math.exp(-2 * x)) - 1) * h;
        }
        FuzzyEvaluator s = oneTerm("sigm 2 0", CogMode.EXACT);
        s.setInput(0, 1);
        s.evaluate();
        assertThat(s.output(0)).isCloseTo(num / 4.5, within(1e-4));
    }

    @Test
    void unmergedSumsOfManyRulesOnOneTerm() {
        StringBuilder rules = new StringBuilder();
        for (int k = 1; k <= 14; k++) {
            rules.append("RULE ").append(k).append(" : IF x IS lo THEN y IS down;\n");
        }
        rules.append("RULE 15 : IF x IS hi THEN y IS up;\n");
        for (String accu : List.of("SUM", "BSUM", "MAX")) {
            for (CogMode mode : CogMode.values()) {
                FuzzyEvaluator e = FuzzySystem.parse("""
                        FUNCTION_BLOCK many
                        VAR_INPUT x : REAL; END_VAR
                        VAR_OUTPUT y : REAL; END_VAR
                        FUZZIFY x TERM lo := (0, 1) (1, 0); TERM hi := (0, 0) (1, 1); END_FUZZIFY
                        DEFUZZIFY y TERM down := (0, 1) (10, 0); TERM up := (10, 0) (20, 1); METHOD : COG; END_DEFUZZIFY
                        RULEBLOCK b ACCU : %s;
                        %s
                        END_RULEBLOCK
                        END_FUNCTION_BLOCK
                        """.formatted(accu, rules), "many.fcl").firstBlock().newEvaluator(mode);
                e.setInput(0, 0); // only lo fires, 14 times on the same term
                e.evaluate();
                double tol = mode == CogMode.EXACT ? 1e-12 : 0.03;
                // SUM: 14·down keeps down's centroid; BSUM: min(1, 14·down) is 1 until down = 1/14 at x = 130/14
                double expected = 10.0 / 3;
                if (accu.equals("BSUM")) {
                    double c = 130.0 / 14; // flat 1 on [0, c], then 14·(1 − x/10) down to 0 at 10
                    double area = c + (10 - c) / 2;
                    double moment = c * c / 2 + (10 - c) / 2 * (c + (10 - c) / 3);
                    expected = moment / area;
                }
                assertThat(e.output(0)).as(accu + " " + mode).isCloseTo(expected, within(tol));
            }
        }
    }
}
