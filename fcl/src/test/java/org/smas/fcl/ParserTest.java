package org.smas.fcl;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.smas.fcl.membership.Gaussian;
import org.smas.fcl.membership.GeneralizedBell;
import org.smas.fcl.membership.PiecewiseLinear;
import org.smas.fcl.membership.Sigmoid;
import org.smas.fcl.membership.Singleton;
import org.smas.fcl.membership.Trapezoid;
import org.smas.fcl.membership.Triangle;

/** Every construct of the FCL subset, and every error path with its message and position. */
class ParserTest {

    private static final String FULL = """
            (* a file with every construct *)
            function_block First   // keywords are not case sensitive
            VAR_INPUT
                a : REAL;
                b : real RANGE := (0 .. 10);
                c : REAL;
            END_VAR
            VAR_OUTPUT
                y : REAL;
                z : REAL;
            END_VAR
            FUZZIFY a
                TERM lo := (0, 1) (1, 0);
                TERM hi := (0, 0) (1, 1);
                TERM tri := trian 0 1 2;
                TERM tra := TRAPE 0 1 2 3;
                TERM g := gauss 5 2;
                TERM bell := gbell 2 3 4;
                TERM sig := sigm 2 5;
                TERM one := singleton 7;
                TERM bare := 8;
                RANGE := (0 .. 10);
            END_FUZZIFY
            FUZZIFY b
                TERM lo := (0, 1) (1, 0);
                TERM hi := (0, 0) (1, 1);
            END_FUZZIFY
            FUZZIFY c
                TERM hi := (0, 0) (1, 1);
            END_FUZZIFY
            DEFUZZIFY y
                TERM down := (0, 1) (10, 0);
                TERM up := (10, 0) (20, 1);
                METHOD : COG;
                DEFAULT := 3.5;
                RANGE := (0 .. 20);
            END_DEFUZZIFY
            DEFUZZIFY z
                TERM ten := singleton 10;
                TERM twenty := 20;
                METHOD : COGS;
                DEFAULT := NC;
            END_DEFUZZIFY
            /* two rule blocks */
            RULEBLOCK r1
                AND : PROD;
                ACT : PROD;
                ACCU : SUM;
                RULE 1 : IF a IS hi AND b IS lo THEN z IS ten;
                RULE 2 : IF (a IS hi OR b IS hi) AND NOT c IS hi THEN z IS twenty WITH 0.5;
                RULE 3 : IF a IS NOT lo THEN z IS twenty, y IS up;
            END_RULEBLOCK
            RULEBLOCK r2
                OR : BSUM;
                RULE first : IF NOT (a IS lo) THEN y IS down;
            END_RULEBLOCK
            END_FUNCTION_BLOCK

            FUNCTION_BLOCK Second
            VAR_INPUT x : REAL; END_VAR
            VAR_OUTPUT w : REAL; END_VAR
            FUZZIFY x TERM any := (0, 1); END_FUZZIFY
            DEFUZZIFY w TERM t := trian 0 1 2; METHOD : MM; END_DEFUZZIFY
            RULEBLOCK only ACCU : MAX; RULE 1 : IF x IS any THEN w IS t; END_RULEBLOCK
            END_FUNCTION_BLOCK
            """;

    @Test
    void readsEveryConstruct() {
        FuzzySystem s = FuzzySystem.parse(FULL, "full.fcl");
        assertThat(s.blocks()).extracting(CompiledBlock::name).containsExactly("First", "Second");
        CompiledBlock f = s.block("first");
        assertThat(f.inputs()).extracting(InputVariable::name).containsExactly("a", "b", "c");
        assertThat(f.inputs().get(1).declaredMin()).isEqualTo(0);
        assertThat(f.inputs().get(1).declaredMax()).isEqualTo(10);
        InputVariable a = f.inputs().get(0);
        assertThat(a.terms()).extracting(t -> (Object) t.membership().getClass()).containsExactly(PiecewiseLinear.class,
                PiecewiseLinear.class, Triangle.class, Trapezoid.class, Gaussian.class, GeneralizedBell.class,
                Sigmoid.class, Singleton.class, Singleton.class);
        assertThat(a.terms().get(2).membership()).isEqualTo(new Triangle(0, 1, 2));
        assertThat(a.terms().get(3).membership()).isEqualTo(new Trapezoid(0, 1, 2, 3));
        assertThat(a.terms().get(4).membership()).isEqualTo(new Gaussian(5, 2));
        assertThat(a.terms().get(8).membership()).isEqualTo(new Singleton(8));

        OutputVariable y = f.outputs().get(0);
        assertThat(y.accumulation()).as("ACCU from the rule block that writes y").isEqualTo(Accumulation.SUM);
        assertThat(y.method()).isEqualTo(DefuzzMethod.COG);
        assertThat(y.defaultValue()).isEqualTo(3.5);
        assertThat(y.keepLast()).isFalse();
        assertThat(y.rangeGiven()).isTrue();
        OutputVariable z = f.outputs().get(1);
        assertThat(z.accumulation()).as("ACCU from the rule block").isEqualTo(Accumulation.SUM);
        assertThat(z.method()).isEqualTo(DefuzzMethod.COGS);
        assertThat(z.keepLast()).isTrue();

        assertThat(f.rules()).extracting(RuleInfo::qualifiedName).containsExactly("r1_1", "r1_2", "r1_3", "r2_first");
        assertThat(f.rules().get(1).weight()).isEqualTo(0.5);
        assertThat(f.rules().get(0).connectives()).isEqualTo(Connectives.PROD_ASUM);
        assertThat(f.rules().get(0).activation()).isEqualTo(Activation.PROD);
        assertThat(f.rules().get(3).connectives()).as("OR : BSUM picks BDIF/BSUM").isEqualTo(Connectives.BDIF_BSUM);
        assertThat(f.rules().get(3).activation()).isEqualTo(Activation.MIN);
        assertThat(f.rules().get(1).text())
                .isEqualTo("IF (a IS hi OR b IS hi) AND NOT c IS hi THEN z IS twenty WITH 0.5");
        assertThat(f.rules().get(1).line()).isEqualTo(50);
        assertThat(s.block("Second").outputs().get(0).method()).isEqualTo(DefuzzMethod.MM);
    }

    @Test
    void evaluatesTheParsedRules() {
        CompiledBlock f = FuzzySystem.parse(FULL, "full.fcl").block("First");
        FuzzyEvaluator e = f.newEvaluator();
        e.setVariable("a", 0.6);
        e.setVariable("b", 0.5);
        e.setVariable("c", 0.2);
        e.evaluate();
        // r1 (PROD/ASUM): rule 1 = hi(a)·lo(b) = 0.6·0.5; rule 2 = ((0.6 ASUM 0.5) · (1 − 0.2)) · 0.5 = 0.8·0.8·0.5
        assertThat(e.ruleDegree(0)).isCloseTo(0.3, within(1e-15));
        assertThat(e.ruleDegree(1)).isCloseTo(0.32, within(1e-15));
        assertThat(e.ruleDegree(2)).isCloseTo(0.6, within(1e-15)); // NOT lo = 1 − 0.4
        assertThat(e.ruleDegree(3)).isCloseTo(0.6, within(1e-15));
        // z: COGS with SUM: ten 0.3, twenty 0.32 + 0.6 → (3 + 18.4) / 1.22
        assertThat(e.getVariable("z")).isCloseTo((10 * 0.3 + 20 * 0.92) / 1.22, within(1e-12));
    }

    @Test
    void commentsOfAllThreeKindsAreSkipped() {
        String text = """
                // line comment
                FUNCTION_BLOCK (* block
                comment over lines *) c /* c-style */
                VAR_INPUT x : REAL; END_VAR // trailing
                VAR_OUTPUT y : REAL; END_VAR
                FUZZIFY x TERM t := (0, 1); END_FUZZIFY
                DEFUZZIFY y TERM u := trian 0 1 2; ACCU : MAX; METHOD : COG; DEFAULT := 0; END_DEFUZZIFY
                RULEBLOCK r RULE 1 : IF x IS t THEN y IS u; END_RULEBLOCK
                END_FUNCTION_BLOCK
                """;
        CompiledBlock b = FuzzySystem.parse(text, "c.fcl").block("c");
        FuzzyEvaluator e = b.newEvaluator();
        e.setInput(0, 0);
        e.evaluate();
        assertThat(e.output(0)).isCloseTo(1.0, within(1e-12));
    }

    @Test
    void accuInDefuzzifyAndInRuleBlockGiveTheSameSystem() {
        String inDefuzzify = system("ACCU : MAX;", "");
        String inRuleBlock = system("", "ACCU : MAX;");
        for (double x = 0; x <= 1; x += 0.125) {
            FuzzyEvaluator a = FuzzySystem.parse(inDefuzzify, "a.fcl").firstBlock().newEvaluator();
            FuzzyEvaluator b = FuzzySystem.parse(inRuleBlock, "b.fcl").firstBlock().newEvaluator();
            a.setInput(0, x);
            b.setInput(0, x);
            a.evaluate();
            b.evaluate();
            assertThat(a.output(0)).isEqualTo(b.output(0));
        }
        assertThat(FuzzySystem.parse(inRuleBlock, "b.fcl").firstBlock().outputs().get(0).accumulation())
                .isEqualTo(Accumulation.MAX);
    }

    @Test
    void missingAccuMeansSumWithAWarning() {
        CompiledBlock b = FuzzySystem.parse(system("", ""), "n.fcl").firstBlock();
        assertThat(b.outputs().get(0).accumulation()).isEqualTo(Accumulation.SUM);
        assertThat(b.warnings()).anyMatch(w -> w.contains("no ACCU for y"));
    }

    @Test
    void warnsAboutUnparenthesisedAndOrAndConflictingConnectives() {
        String text = """
                FUNCTION_BLOCK w
                VAR_INPUT x : REAL; v : REAL RANGE := (0 .. 1); END_VAR
                VAR_OUTPUT y : REAL; END_VAR
                FUZZIFY x TERM t := (0, 1); END_FUZZIFY
                FUZZIFY v TERM t := (0, 1); END_FUZZIFY
                DEFUZZIFY y TERM u := trian 0 1 2; ACCU : MAX; METHOD : COG; END_DEFUZZIFY
                RULEBLOCK r AND : MIN; OR : ASUM;
                  RULE 1 : IF x IS t OR v IS t AND x IS t THEN y IS u;
                END_RULEBLOCK
                END_FUNCTION_BLOCK
                """;
        CompiledBlock b = FuzzySystem.parse(text, "w.fcl").firstBlock();
        assertThat(b.warnings()).anyMatch(w -> w.startsWith("8:") && w.contains("mixes AND and OR"));
        assertThat(b.warnings()).anyMatch(w -> w.contains("AND PROD, OR ASUM"));
        assertThat(b.warnings()).anyMatch(w -> w.startsWith("2:") && w.contains("RANGE in the declaration of v"));
    }

    /** A one-input, one-output system with optional ACCU lines. */
    static String system(String defuzzifyExtra, String ruleBlockExtra) {
        return """
                FUNCTION_BLOCK s
                VAR_INPUT x : REAL; END_VAR
                VAR_OUTPUT y : REAL; END_VAR
                FUZZIFY x TERM lo := (0, 1) (1, 0); TERM hi := (0, 0) (1, 1); END_FUZZIFY
                DEFUZZIFY y TERM a := (0, 0) (10, 1) (20, 0); TERM b := (10, 0) (20, 1) (30, 0);
                  %s METHOD : COG; DEFAULT := 0; END_DEFUZZIFY
                RULEBLOCK r %s
                  RULE 1 : IF x IS lo THEN y IS a;
                  RULE 2 : IF x IS hi THEN y IS b;
                END_RULEBLOCK
                END_FUNCTION_BLOCK
                """.formatted(defuzzifyExtra, ruleBlockExtra);
    }

    private static final String OK_HEAD = """
            FUNCTION_BLOCK e
            VAR_INPUT x : REAL; END_VAR
            VAR_OUTPUT y : REAL; END_VAR
            FUZZIFY x TERM lo := (0, 1) (1, 0); END_FUZZIFY
            DEFUZZIFY y TERM a := trian 0 1 2; ACCU : MAX; METHOD : COG; END_DEFUZZIFY
            """;

    @ParameterizedTest(name = "{0}")
    @CsvSource(delimiter = '|', textBlock = """
            empty file                | ''                                                        | 1 | 1  | expected 'FUNCTION_BLOCK', found end of file
            bad section               | FUNCTION_BLOCK e\\n VAR_IN x : REAL;                      | 2 | 2  | expected VAR_INPUT, VAR_OUTPUT, FUZZIFY, DEFUZZIFY, RULEBLOCK or END_FUNCTION_BLOCK, found 'VAR_IN'
            missing semicolon         | FUNCTION_BLOCK e\\nVAR_INPUT x : REAL END_VAR             | 2 | 20 | expected ';' after the declaration of x, found 'END_VAR'
            not REAL                  | FUNCTION_BLOCK e\\nVAR_INPUT x : INT; END_VAR             | 2 | 15 | expected type REAL, found 'INT'
            unclosed comment          | FUNCTION_BLOCK e (* open                                   | 1 | 18 | comment is not closed (expected '*)')
            bad character             | FUNCTION_BLOCK e\\n VAR_INPUT x # REAL;                    | 2 | 14 | unexpected character '#'
            bad range                 | FUNCTION_BLOCK e\\nVAR_INPUT x : REAL RANGE := (0, 1);    | 2 | 31 | expected '..' in the range, found ','
            unterminated file         | FUNCTION_BLOCK e\\nVAR_INPUT x : REAL; END_VAR            | 2 | 28 | expected VAR_INPUT, VAR_OUTPUT, FUZZIFY, DEFUZZIFY, RULEBLOCK or END_FUNCTION_BLOCK, found end of file
            """)
    void syntaxErrorsNameWhatWasExpectedAndWhere(String what, String text, int line, int column, String message) {
        String src = text.replace("\\n", "\n");
        assertThatThrownBy(() -> FuzzySystem.parse(src, "bad.fcl"))
                .isInstanceOfSatisfying(FclException.class, e -> {
                    assertThat(e.problem()).isEqualTo(message);
                    assertThat(e.line()).isEqualTo(line);
                    assertThat(e.column()).isEqualTo(column);
                    assertThat(e.getMessage()).isEqualTo("bad.fcl:" + line + ":" + column + ": " + message);
                });
    }

    @ParameterizedTest(name = "{0}")
    @CsvSource(delimiter = '|', textBlock = """
            unknown variable in rule  | RULEBLOCK r RULE 1 : IF speed IS lo THEN y IS a; END_RULEBLOCK | 6 | 25 | unknown input variable 'speed' (inputs: x)
            unknown term in rule      | RULEBLOCK r RULE 1 : IF x IS high THEN y IS a; END_RULEBLOCK   | 6 | 30 | unknown term 'high' of x (terms: lo)
            unknown output            | RULEBLOCK r RULE 1 : IF x IS lo THEN q IS a; END_RULEBLOCK     | 6 | 38 | unknown output variable 'q' (outputs: y)
            unknown output term       | RULEBLOCK r RULE 1 : IF x IS lo THEN y IS big; END_RULEBLOCK   | 6 | 43 | unknown term 'big' of y (terms: a)
            output in condition       | RULEBLOCK r RULE 1 : IF y IS a THEN y IS a; END_RULEBLOCK      | 6 | 25 | y is an output; a condition must name an input
            input as consequent       | RULEBLOCK r RULE 1 : IF x IS lo THEN x IS lo; END_RULEBLOCK    | 6 | 38 | x is an input; a consequent must name an output
            missing THEN              | RULEBLOCK r RULE 1 : IF x IS lo y IS a; END_RULEBLOCK          | 6 | 33 | expected AND, OR or THEN, found 'y'
            missing IS                | RULEBLOCK r RULE 1 : IF x lo THEN y IS a; END_RULEBLOCK        | 6 | 27 | expected IS after x, found 'lo'
            unclosed parenthesis      | RULEBLOCK r RULE 1 : IF (x IS lo THEN y IS a; END_RULEBLOCK    | 6 | 34 | expected AND, OR or ')', found 'THEN'
            weight out of range       | RULEBLOCK r RULE 1 : IF x IS lo THEN y IS a WITH 2; END_RULEBLOCK | 6 | 50 | a weight between 0 and 1, found 2
            bad AND                   | RULEBLOCK r AND : MAX; END_RULEBLOCK                           | 6 | 19 | expected MIN, PROD, BDIF, DMIN, NIPMIN or HAMACHER, found 'MAX'
            bad OR                    | RULEBLOCK r OR : MIN; END_RULEBLOCK                            | 6 | 18 | expected MAX, ASUM, BSUM, DMAX, NIPMAX or EINSTEIN, found 'MIN'
            bad ACT                   | RULEBLOCK r ACT : MAX; END_RULEBLOCK                           | 6 | 19 | expected MIN or PROD, found 'MAX'
            bad ACCU                  | RULEBLOCK r ACCU : MIN; END_RULEBLOCK                          | 6 | 20 | expected MAX, SUM, BSUM, NSUM or PROBOR, found 'MIN'
            contradicting ACCU        | RULEBLOCK r ACCU : SUM; RULE 1 : IF x IS lo THEN y IS a; END_RULEBLOCK | 6 | 11 | ACCU : SUM of rule block r contradicts ACCU : MAX for y
            bad item in rule block    | RULEBLOCK r TERM t := 1; END_RULEBLOCK                         | 6 | 13 | expected AND, OR, ACT, ACCU, RULE or END_RULEBLOCK, found 'TERM'
            duplicate rule block      | RULEBLOCK r END_RULEBLOCK RULEBLOCK r END_RULEBLOCK            | 6 | 37 | rule block r is defined twice (first at 6:11)
            """)
    void ruleErrorsFailAtLoadWithPosition(String what, String ruleBlock, int line, int column, String message) {
        String src = OK_HEAD + ruleBlock + "\nEND_FUNCTION_BLOCK\n";
        assertThatThrownBy(() -> FuzzySystem.parse(src, "r.fcl"))
                .isInstanceOfSatisfying(FclException.class, e -> {
                    assertThat(e.problem()).isEqualTo(message);
                    assertThat(e.line()).as("line").isEqualTo(line);
                    assertThat(e.column()).as("column").isEqualTo(column);
                });
    }

    @ParameterizedTest(name = "{0}")
    @CsvSource(delimiter = '|', textBlock = """
            unsorted points           | FUZZIFY x TERM t := (1, 0) (0, 1); END_FUZZIFY          | 4 | 29 | points must be sorted by x (0 after 1)
            degree above one          | FUZZIFY x TERM t := (0, 1.5); END_FUZZIFY               | 4 | 25 | a membership degree between 0 and 1, found 1.5
            bad trian                 | FUZZIFY x TERM t := trian 2 1 0; END_FUZZIFY            | 4 | 21 | term t: trian needs a <= b <= c
            bad gauss                 | FUZZIFY x TERM t := gauss 0 0; END_FUZZIFY              | 4 | 21 | term t: gauss needs a positive standard deviation
            unknown shape             | FUZZIFY x TERM t := triangle 0 1 2; END_FUZZIFY         | 4 | 21 | expected points (x, y), a number or one of trian, trape, gauss, gauss2, gbell, sigm, dsigm, cosine, singleton, function, found 'triangle'
            too few numbers           | FUZZIFY x TERM t := trape 0 1 2; END_FUZZIFY            | 4 | 32 | expected 4 numbers or variable names after trape, found ';'
            duplicate term            | FUZZIFY x TERM t := 1; TERM T := 2; END_FUZZIFY         | 4 | 29 | term T of x is defined twice (first at 4:16)
            undeclared fuzzify        | FUZZIFY q TERM t := 1; END_FUZZIFY                      | 4 | 9  | FUZZIFY names q, which is not declared in VAR_INPUT
            fuzzify of an output      | FUZZIFY y TERM t := 1; END_FUZZIFY                      | 4 | 9  | y is an output: use DEFUZZIFY
            """)
    void definitionErrorsFailAtLoadWithPosition(String what, String fuzzify, int line, int column, String message) {
        String src = "FUNCTION_BLOCK e\nVAR_INPUT x : REAL; END_VAR\nVAR_OUTPUT y : REAL; END_VAR\n" + fuzzify
                + "\nEND_FUNCTION_BLOCK\n";
        assertThatThrownBy(() -> FuzzySystem.parse(src, "d.fcl"))
                .isInstanceOfSatisfying(FclException.class, e -> {
                    assertThat(e.problem()).isEqualTo(message);
                    assertThat(e.line()).as("line").isEqualTo(line);
                    assertThat(e.column()).as("column").isEqualTo(column);
                });
    }

    @ParameterizedTest(name = "{0}")
    @CsvSource(delimiter = '|', textBlock = """
            singletons need COGS      | TERM s := singleton 1; METHOD : COG;          | 5 | 45 | singleton terms of y need METHOD : COGS or COGF (found COG)
            COGS needs singletons     | TERM s := trian 0 1 2; METHOD : COGS;         | 5 | 45 | METHOD : COGS needs singleton terms only, but y has continuous terms
            bad method                | TERM s := trian 0 1 2; METHOD : CENTROID;     | 5 | 45 | expected COG, COGS, COA, MM, LM or RM, found 'CENTROID'
            bad default               | TERM s := trian 0 1 2; DEFAULT := none;       | 5 | 47 | expected a number or NC, found 'none'
            """)
    void outputErrorsFailAtLoadWithPosition(String what, String items, int line, int column, String message) {
        String src = "FUNCTION_BLOCK e\nVAR_INPUT x : REAL; END_VAR\nVAR_OUTPUT y : REAL; END_VAR\n"
                + "FUZZIFY x TERM t := 1; END_FUZZIFY\nDEFUZZIFY y " + items + " END_DEFUZZIFY\nEND_FUNCTION_BLOCK\n";
        assertThatThrownBy(() -> FuzzySystem.parse(src, "o.fcl"))
                .isInstanceOfSatisfying(FclException.class, e -> {
                    assertThat(e.problem()).isEqualTo(message);
                    assertThat(e.line()).as("line").isEqualTo(line);
                    assertThat(e.column()).as("column").isEqualTo(column);
                });
    }

    @Test
    void duplicatesAreRejected() {
        assertThatThrownBy(() -> FuzzySystem.parse(
                "FUNCTION_BLOCK e\nVAR_INPUT x : REAL; X : REAL; END_VAR\nEND_FUNCTION_BLOCK", "v.fcl"))
                .hasMessage("v.fcl:2:21: variable X is declared twice (first at 2:11)");
        String one = "FUNCTION_BLOCK e\nEND_FUNCTION_BLOCK\n";
        assertThatThrownBy(() -> FuzzySystem.parse(one + one, "b.fcl"))
                .hasMessage("b.fcl:3:1: function block e is defined twice (first at 1:1)");
    }

    @Test
    void unreadableFilesAndResourcesFailClearly() {
        assertThatThrownBy(() -> FuzzySystem.load(java.nio.file.Path.of("/nonexistent/x.fcl")))
                .isInstanceOf(FclException.class).hasMessageStartingWith("/nonexistent/x.fcl: cannot read");
        assertThatThrownBy(() -> FuzzySystem.fromResource("fcl/none.fcl"))
                .isInstanceOf(FclException.class).hasMessage("fcl/none.fcl: no such resource on the classpath");
        FuzzySystem s = FuzzySystem.parse(FULL, "full.fcl");
        assertThatThrownBy(() -> s.block("Third")).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("blocks: First, Second");
        assertThatThrownBy(() -> s.firstBlock().inputIndex("q")).hasMessageContaining("inputs: a, b, c");
        assertThatThrownBy(() -> s.firstBlock().outputIndex("q")).hasMessageContaining("outputs: y, z");
    }

    @Test
    void absurdInputFailsCleanly() {
        String deep = OK_HEAD + "RULEBLOCK r RULE 1 : IF " + "(".repeat(5000) + "x IS lo" + ")".repeat(5000)
                + " THEN y IS a; END_RULEBLOCK\nEND_FUNCTION_BLOCK\n";
        assertThatThrownBy(() -> FuzzySystem.parse(deep, "deep.fcl")).isInstanceOf(FclException.class)
                .hasMessage("deep.fcl:6:125: condition nested more than 100 levels deep");
        String huge = OK_HEAD.replace("(0, 1) (1, 0)", "(0, 1) (1e999, 0)") + "END_FUNCTION_BLOCK\n";
        assertThatThrownBy(() -> FuzzySystem.parse(huge, "huge.fcl")).isInstanceOf(FclException.class)
                .hasMessage("huge.fcl:4:30: number out of range: 1e999");
    }
}
