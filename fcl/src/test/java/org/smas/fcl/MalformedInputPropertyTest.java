package org.smas.fcl;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;

import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;

/** Whatever the text, loading either succeeds or fails with an FclException that has a position. */
class MalformedInputPropertyTest {

    private static final List<String> WORDS = List.of("FUNCTION_BLOCK", "END_FUNCTION_BLOCK", "VAR_INPUT",
            "VAR_OUTPUT", "END_VAR", "REAL", "RANGE", "FUZZIFY", "END_FUZZIFY", "DEFUZZIFY", "END_DEFUZZIFY",
            "TERM", "trian", "trape", "gauss", "singleton", "ACCU", "METHOD", "DEFAULT", "NC", "COG", "COGS", "MM",
            "MAX", "SUM", "BSUM", "MIN", "PROD", "ASUM", "BDIF", "RULEBLOCK", "END_RULEBLOCK", "AND", "OR", "NOT",
            "ACT", "RULE", "IF", "IS", "THEN", "WITH", "x", "y", "t", ":=", ":", ";", "(", ")", ",", "..", "0", "1",
            "-2.5", "1e3", "0.5", "(*", "*)", "//", "\n", "#", "/*", ".",
            // jFuzzyLogic's further constructs
            "FUNCTION", "COGF", "COA", "LM", "RM", "NSUM", "PROBOR", "DMIN", "NIPMAX", "HAMACHER", "EINSTEIN",
            "gauss2", "dsigm", "cosine", "SINGLETONS", "SIN", "LOG", "*", "/", "^", "%", "+", "-", "\uFEFF");

    @Provide
    Arbitrary<String> soup() {
        return Arbitraries.of(WORDS).list().ofMaxSize(80).map(l -> String.join(" ", l));
    }

    @Provide
    Arbitrary<String> mutated() {
        String good = ParserTest.system("ACCU : MAX;", "");
        return Arbitraries.integers().between(0, good.length() - 1).list().ofMinSize(1).ofMaxSize(4)
                .flatMap(cuts -> Arbitraries.of(WORDS).list().ofSize(cuts.size()).map(ins -> {
                    StringBuilder sb = new StringBuilder(good);
                    for (int i = 0; i < cuts.size(); i++) {
                        int at = Math.min(cuts.get(i), sb.length());
                        int end = Math.min(sb.length(), at + (i % 3));
                        sb.replace(at, end, ins.get(i));
                    }
                    return sb.toString();
                }));
    }

    private static void loadsOrFailsCleanly(String text) {
        try {
            FuzzySystem s = FuzzySystem.parse(text, "f.fcl");
            for (CompiledBlock b : s.blocks()) {
                for (CogMode mode : CogMode.values()) {
                    FuzzyEvaluator e = b.newEvaluator(mode);
                    for (int i = 0; i < b.inputs().size(); i++) {
                        e.setInput(i, 0.5);
                    }
                    e.evaluate();
                }
            }
        } catch (FclException e) {
            assertThat(e.line()).isPositive();
            assertThat(e.column()).isPositive();
            assertThat(e.getMessage()).startsWith("f.fcl:" + e.line() + ":" + e.column() + ": ");
        }
    }

    @Property(tries = 400)
    void tokenSoup(@ForAll("soup") String text) {
        loadsOrFailsCleanly(text);
    }

    @Property(tries = 400)
    void mutatedFiles(@ForAll("mutated") String text) {
        loadsOrFailsCleanly(text);
    }
}
