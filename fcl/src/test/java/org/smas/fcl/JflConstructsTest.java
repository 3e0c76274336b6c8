package org.smas.fcl;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.api.Test;
import org.smas.fcl.membership.Cosine;
import org.smas.fcl.membership.DifferenceSigmoid;
import org.smas.fcl.membership.Gaussian2;

/**
 * One conformance test per jFuzzyLogic construct this engine added (semantics in
 * testdata/README.md and jFuzzyLogic's grammar); every expected value is worked out
 * in the comments. The rule files are written here, not taken from jFuzzyLogic.
 */
class JflConstructsTest {

    private static final String TIPPER = """
            FUNCTION_BLOCK tip
            VAR_INPUT
                service : REAL;
                RANGE := (0 .. 10);
                food : REAL; RANGE := (0 .. 10);
            END_VAR
            VAR_OUTPUT
                tip : REAL;
                RANGE := (0 .. 30);
            END_VAR
            FUZZIFY service TERM poor := (0, 1) (4, 0); TERM good := (1, 0) (4, 1) (6, 1) (9, 0);
              TERM excellent := (6, 0) (9, 1); END_FUZZIFY
            FUZZIFY food TERM rancid := (0, 1) (1, 1) (3, 0); TERM delicious := (7, 0) (9, 1); END_FUZZIFY
            DEFUZZIFY tip
              TERM cheap := (0, 0) (5, 1) (10, 0); TERM average := (10, 0) (15, 1) (20, 0);
              TERM generous := (20, 0) (25, 1) (30, 0);
              METHOD : COG; DEFAULT := 0;
            END_DEFUZZIFY
            RULEBLOCK No1
              AND : MIN; ACT : MIN; ACCU : MAX;
              RULE 1 : IF service IS poor OR food IS rancid THEN tip IS cheap;
              RULE 2 : IF service IS good THEN tip IS average;
              RULE 3 : IF service IS excellent AND food IS delicious THEN tip IS generous;
            END_RULEBLOCK
            END_FUNCTION_BLOCK
            """;

    private static double eval(CompiledBlock b, CogMode mode, double... in) {
        FuzzyEvaluator e = b.newEvaluator(mode);
        for (int i = 0; i < in.length; i++) {
            e.setInput(i, in[i]);
        }
        e.evaluate();
        return e.output(0);
    }

    @Test
    void rangeAfterADeclarationLoadsEvaluatesAndDoesNotClampInputs() {
        CompiledBlock ranged = FuzzySystem.parse(TIPPER, "tipper.fcl").firstBlock();
        assertThat(ranged.inputs().get(0).declaredMin()).isEqualTo(0);
        assertThat(ranged.inputs().get(1).declaredMax()).isEqualTo(10);
        assertThat(ranged.warnings()).anyMatch(w -> w.contains("RANGE in the declaration of service is ignored"));
        // service 2.5: poor 0.375, good 0.5; food 2: rancid 0.5 → cheap and average both clipped at 0.5:
        // equal areas with centroids 5 and 15 → 10
        assertThat(eval(ranged, CogMode.EXACT, 2.5, 2)).isCloseTo(10, within(1e-12));
        assertThat(eval(ranged, CogMode.JFL, 2.5, 2)).isCloseTo(10, within(0.03));
        // jFuzzyLogic ignores the declaration's RANGE: the same file without it gives the same bits, even outside 0..10
        CompiledBlock plain = FuzzySystem.parse(TIPPER.replace("RANGE := (0 .. 10);", "").replace(
                "    RANGE := (0 .. 30);\n", ""), "plain.fcl").firstBlock();
        for (CogMode mode : CogMode.values()) {
            for (double s = -3; s <= 13; s += 0.5) {
                for (double f = -2; f <= 12; f += 1) {
                    assertThat(eval(ranged, mode, s, f)).isEqualTo(eval(plain, mode, s, f));
                }
            }
        }
    }

    @Test
    void aLeadingByteOrderMarkIsSkippedAndColumnsCountFromAfterIt() {
        assertThat(FuzzySystem.parse("\uFEFF" + TIPPER, "bom.fcl").firstBlock().name()).isEqualTo("tip");
        assertThatThrownBy(() -> FuzzySystem.parse("\uFEFFFUNCTION_BLOCK e VAR_INPUT x : INT;", "bom.fcl"))
                .hasMessage("bom.fcl:1:32: expected type REAL, found 'INT'");
    }

    /** t1 := 0.5 everywhere on [0, 10], t2 := x/10; both rules fire fully, so the set is t1 ⊕ t2. */
    private static CompiledBlock twoTerms(String accu, String method) {
        return FuzzySystem.parse("""
                FUNCTION_BLOCK a
                VAR_INPUT x : REAL; END_VAR
                VAR_OUTPUT y : REAL; END_VAR
                FUZZIFY x TERM all := (0, 1); END_FUZZIFY
                DEFUZZIFY y TERM t1 := (0, 0.5) (10, 0.5); TERM t2 := (0, 0) (10, 1); METHOD : %s; DEFAULT := -1;
                END_DEFUZZIFY
                RULEBLOCK b ACT : MIN; ACCU : %s;
                  RULE 1 : IF x IS all THEN y IS t1;
                  RULE 2 : IF x IS all THEN y IS t2;
                END_RULEBLOCK
                END_FUNCTION_BLOCK
                """.formatted(method, accu), "a.fcl").firstBlock();
    }

    @ParameterizedTest(name = "{0} {1}")
    @CsvSource({
        // MAX: 0.5 on [0,5], x/10 on [5,10]: (6.25 + 875/30) / 6.25
        "MAX,    COG, 5.666666666666667",
        // SUM: 0.5 + x/10: (25 + 1000/30) / 10
        "SUM,    COG, 5.833333333333333",
        // BSUM and NSUM: min(1, 0.5 + x/10): (6.25 + 125/30 + 37.5) / 8.75
        "BSUM,   COG, 5.476190476190476",
        "NSUM,   COG, 5.476190476190476",
        // PROBOR: 0.5 + x/10 − 0.05·x = 0.5 + 0.05·x: (25 + 50/3) / 7.5 = 50/9
        "PROBOR, COG, 5.555555555555555",
        // the maximum set: NSUM/BSUM [5, 10]; PROBOR only x = 10; SUM only x = 10 (value 1.5)
        "NSUM,   LM,  5",
        "NSUM,   RM,  10",
        "NSUM,   MM,  7.5",
        "PROBOR, LM,  10",
        "PROBOR, MM,  10",
        "SUM,    MM,  10",
        // COA under SUM: 0.5c + 0.05c² = 5 → c = 5(√5 − 1)
        "SUM,    COA, 6.180339887498949",
        // COA under MAX: 2.5 + ∫5..c x/10 = 3.125 → c² = 25 + 12.5
        "MAX,    COA, 6.123724356957945",
    })
    void accumulationsAndDefuzzifiers(String accu, String method, double expected) {
        CompiledBlock b = twoTerms(accu, method);
        assertThat(eval(b, CogMode.EXACT, 0)).isCloseTo(expected, within(1e-12));
        // jFuzzyLogic's sampled value (step 0.01) is within a couple of steps of the exact one
        assertThat(eval(b, CogMode.JFL, 0)).isCloseTo(expected, within(0.021));
    }

    @Test
    void curvedTermsOfJFuzzyLogic() {
        // cosine 4 4 at 6: (cos(2π/4) + 1)/2 = 1/2; 0 beyond center ± width
        assertThat(new Cosine(4, 4).degree(6)).isCloseTo(0.5, within(1e-15));
        assertThat(new Cosine(4, 4).degree(4)).isEqualTo(1);
        assertThat(new Cosine(4, 4).degree(8.5)).isEqualTo(0);
        // gauss2 2 2 3 1: flat between the means, Gaussian flanks of σ 2 (left) and 1 (right)
        Gaussian2 g2 = new Gaussian2(2, 2, 3, 1);
        assertThat(g2.degree(1)).isCloseTo(Math.exp(-1.0 / 8), within(1e-15));
        assertThat(g2.degree(2.5)).isEqualTo(1);
        assertThat(g2.degree(5)).isCloseTo(Math.exp(-2), within(1e-15));
        assertThat(g2.universeMin()).isEqualTo(-6);
        assertThat(g2.universeMax()).isEqualTo(7);
        // dsigm 1 1 1 3 at 2: 1/(1+e^-1) − 1/(1+e) = tanh(1/2); never below 0
        DifferenceSigmoid ds = new DifferenceSigmoid(1, 1, 1, 3);
        assertThat(ds.degree(2)).isCloseTo(Math.tanh(0.5), within(1e-15));
        assertThat(new DifferenceSigmoid(1, 3, 1, 1).degree(2)).isEqualTo(0);
        assertThat(ds.universeMin()).isEqualTo(-8);
        assertThat(ds.universeMax()).isEqualTo(12);
        // and they parse, in inputs and outputs
        CompiledBlock b = FuzzySystem.parse("""
                FUNCTION_BLOCK c
                VAR_INPUT x : REAL; END_VAR
                VAR_OUTPUT y : REAL; END_VAR
                FUZZIFY x TERM a := COSINE 4 4; TERM b := GAUSS2 2 2 3 1; TERM c := DSIGM 1 1 1 3; END_FUZZIFY
                DEFUZZIFY y TERM u := cosine 1 5; METHOD : COG; DEFAULT := 0; END_DEFUZZIFY
                RULEBLOCK r ACCU : MAX; RULE 1 : IF x IS a THEN y IS u; END_RULEBLOCK
                END_FUNCTION_BLOCK
                """, "c.fcl").firstBlock();
        // a symmetric bump clipped at 1/2 stays centred on 5
        assertThat(eval(b, CogMode.EXACT, 6)).isCloseTo(5, within(1e-9));
    }

    private static final String SUGENO = """
            FUNCTION_BLOCK ts
            VAR_INPUT x : REAL; z : REAL; END_VAR
            VAR_OUTPUT y : REAL; END_VAR
            FUZZIFY x TERM r := (0, 0) (1, 1); END_FUZZIFY
            FUZZIFY z TERM r := (0, 0) (1, 1); END_FUZZIFY
            DEFUZZIFY y
              TERM lin := FUNCTION 2 * x + 1;
              TERM sq := FUNCTION x ^ 2 - z / 2;
              TERM f := FUNCTION ABS(z - 1) + LOG(100) + LN(EXP(2)) + SIN(0);
              TERM m := FUNCTION 3 * x -1;
              TERM two := FUNCTION 4 * x;
              TERM c := 7;
              METHOD : %s; DEFAULT := -1;
            END_DEFUZZIFY
            RULEBLOCK No1 ACCU : MAX;
              %s
            END_RULEBLOCK
            END_FUNCTION_BLOCK
            """;

    @ParameterizedTest(name = "{1}")
    @CsvSource(delimiter = '|', value = {
        // x 0.5, z 0.8: lin = 2, sq = 0.25 − 0.4 = −0.15; (0.5·2 + 0.8·(−0.15)) / 1.3
        "COGF | RULE 1 : IF x IS r THEN y IS lin; RULE 2 : IF z IS r THEN y IS sq; | 0.676923076923077",
        "COGS | RULE 1 : IF x IS r THEN y IS lin; RULE 2 : IF z IS r THEN y IS sq; | 0.676923076923077",
        // f = |0.8 − 1| + 2 + 2 + 0 = 4.2 with the singleton 7: (0.8·4.2 + 0.5·7) / 1.3
        "COGF | RULE 1 : IF z IS r THEN y IS f; RULE 2 : IF x IS r THEN y IS c; | 5.276923076923077",
        // "3 * x -1" is 3x − 1 = 0.5 (the lexer reads "-1" as a number; it is a subtraction here)
        "COGF | RULE 1 : IF x IS r THEN y IS m; | 0.5",
        // lin = 2x + 1 and two = 4x both land on 2: one weight, MAX(0.5, 0.8); with c: (0.8·2 + 0.5·7) / 1.3
        "COGF | RULE 1 : IF x IS r THEN y IS lin; RULE 2 : IF z IS r THEN y IS two; RULE 3 : IF x IS r THEN y IS c; | 3.923076923076923",
    })
    void takagiSugenoFunctionTerms(String method, String rules, double expected) {
        CompiledBlock b = FuzzySystem.parse(SUGENO.formatted(method, rules), "ts.fcl").firstBlock();
        for (CogMode mode : CogMode.values()) {
            assertThat(eval(b, mode, 0.5, 0.8)).as(mode.name()).isCloseTo(expected, within(1e-12));
        }
    }

    @Test
    void blocksJFuzzyLogicLoadsThatHaveNoNameNoTermsOrNoUniverse() {
        CompiledBlock b = FuzzySystem.parse("""
                FUNCTION_BLOCK n
                VAR_INPUT x : REAL; END_VAR
                VAR_OUTPUT y : REAL; p : REAL; q : REAL; w : REAL; END_VAR
                FUZZIFY x TERM all := (0, 1); END_FUZZIFY
                DEFUZZIFY y DEFAULT := 1; END_DEFUZZIFY
                DEFUZZIFY p TERM at2 := (2, 1) (2, 1); METHOD : COG; DEFAULT := -1; END_DEFUZZIFY
                DEFUZZIFY q TERM at2 := (2, 1) (2, 1); METHOD : MM; DEFAULT := -1; END_DEFUZZIFY
                RULEBLOCK
                  ACCU : MAX;
                  RULE 1 : IF x IS all THEN p IS at2, q IS at2;
                END_RULEBLOCK
                END_FUNCTION_BLOCK
                """, "n.fcl").firstBlock();
        assertThat(b.warnings()).anyMatch(w -> w.contains("output y has no terms"))
                .anyMatch(w -> w.contains("output p has an empty universe [2, 2]"))
                .anyMatch(w -> w.contains("output w has no DEFUZZIFY block"))
                .anyMatch(w -> w.contains("a rule block without a name"));
        for (CogMode mode : CogMode.values()) {
            FuzzyEvaluator e = b.newEvaluator(mode);
            e.setInput(0, 0);
            e.evaluate();
            assertThat(e.output(b.outputIndex("y"))).isEqualTo(1); // no terms: always its DEFAULT
            assertThat(e.output(b.outputIndex("p"))).isEqualTo(2); // an empty universe: the point itself
            assertThat(e.output(b.outputIndex("q"))).isEqualTo(2);
            assertThat(e.output(b.outputIndex("w"))).isNaN(); // no DEFAULT, nothing ever fired
        }
    }

    @Test
    void inputTermParametersGivenByVariablesReadTheCurrentInputs() {
        CompiledBlock b = FuzzySystem.parse("""
                FUNCTION_BLOCK v
                VAR_INPUT x : REAL; lo : REAL; mid : REAL; hi : REAL; m : REAL; END_VAR
                VAR_OUTPUT y : REAL; END_VAR
                FUZZIFY x TERM good := (lo, 0) (mid, 1) (hi, 0); TERM g := GAUSS m 2; END_FUZZIFY
                DEFUZZIFY y TERM a := (0, 0) (10, 1); METHOD : COG; DEFAULT := -1; END_DEFUZZIFY
                RULEBLOCK r ACCU : MAX;
                  RULE 1 : IF x IS good THEN y IS a;
                  RULE 2 : IF x IS g THEN y IS a;
                END_RULEBLOCK
                END_FUNCTION_BLOCK
                """, "v.fcl").firstBlock();
        for (CogMode mode : CogMode.values()) {
            FuzzyEvaluator e = b.newEvaluator(mode);
            e.setVariable("x", 3);
            e.setVariable("lo", 2);
            e.setVariable("mid", 4);
            e.setVariable("hi", 8);
            e.setVariable("m", 5);
            e.evaluate();
            assertThat(e.ruleDegree(0)).isEqualTo(0.5); // (2,0)(4,1) at 3
            assertThat(e.ruleDegree(1)).isCloseTo(Math.exp(-0.5), within(1e-15)); // exp(−(3−5)²/8)
            assertThat(e.termDegree(0, 0)).isEqualTo(0.5);
            e.setVariable("mid", 6); // the shape follows its variables: (2,0)(6,1) at 3 → 1/4
            e.evaluate();
            assertThat(e.ruleDegree(0)).isEqualTo(0.25);
            e.setVariable("mid", 1); // unsorted points (2, 1, 8): no valid shape, μ NaN → DEFAULT
            e.evaluate();
            assertThat(e.termDegree(0, 0)).isNaN();
            assertThat(e.output(0)).isEqualTo(-1);
        }
    }

    @ParameterizedTest(name = "{0}")
    @CsvSource(delimiter = '|', value = {
        "parameters by variables in an output | FUZZIFY x TERM t := 1; END_FUZZIFY DEFUZZIFY y TERM u := (0, 0) (lo, 1); METHOD : COG; END_DEFUZZIFY | 4 | 66 | term u of output y: membership parameters given by variables (lo) are supported in FUZZIFY only; an output's terms are compiled once, at load",
        "unknown parameter variable | FUZZIFY x TERM t := GAUSS speed 2; END_FUZZIFY | 4 | 27 | unknown input variable 'speed' as a parameter of term t (inputs: x, lo)",
        "singleton by a variable | FUZZIFY x TERM t := singleton lo; END_FUZZIFY | 4 | 31 | a singleton given by a variable (lo) is not supported: write a number, or FUNCTION lo in an output",
        "generalised singleton | FUZZIFY x TERM t := SINGLETONS (1, 0.5) (2, 1); END_FUZZIFY     | 4 | 21 | SINGLETONS (generalised singletons with weights) is not supported: write one singleton term per value",
        "function in an input  | FUZZIFY x TERM t := FUNCTION 2 * x; END_FUZZIFY                 | 4 | 16 | term t of input x: a FUNCTION term is a Takagi–Sugeno consequent, for outputs only",
        "unknown name in a function | FUZZIFY x TERM t := 1; END_FUZZIFY DEFUZZIFY y TERM f := FUNCTION 2 * speed; METHOD : COGF; END_DEFUZZIFY | 4 | 71 | unknown input variable 'speed' in FUNCTION term f (inputs: x, lo)",
        "function, continuous method | FUZZIFY x TERM t := 1; END_FUZZIFY DEFUZZIFY y TERM f := FUNCTION x; METHOD : COG; END_DEFUZZIFY | 4 | 79 | FUNCTION terms of y need METHOD : COGS or COGF (found COG)",
        "DEFAULT = (not :=)    | FUZZIFY x TERM t := 1; END_FUZZIFY DEFUZZIFY y DEFAULT = 0 END_DEFUZZIFY | 4 | 56 | unexpected character '='",
    })
    void whatIsRefusedIsRefusedWithPositionAndReason(String what, String body, int line, int column, String message) {
        String src = "FUNCTION_BLOCK e\nVAR_INPUT x : REAL; lo : REAL; END_VAR\nVAR_OUTPUT y : REAL; END_VAR\n" + body
                + "\nEND_FUNCTION_BLOCK\n";
        assertThatThrownBy(() -> FuzzySystem.parse(src, "r.fcl"))
                .isInstanceOfSatisfying(FclException.class, e -> {
                    assertThat(e.problem()).isEqualTo(message);
                    assertThat(e.line()).as("line").isEqualTo(line);
                    assertThat(e.column()).as("column").isEqualTo(column);
                });
    }
}
