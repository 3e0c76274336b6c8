package org.smas.fcl;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.io.IOException;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;

/**
 * The engine against the reference outputs of testdata/fis: exact centroids, jFuzzyLogic 3.3's
 * sampled results and its rules' degrees of support, over the whole input grids of both systems.
 */
class ConformanceTest {

    private static CompiledBlock reference(String system) {
        return FuzzySystem.load(ReferenceData.fis().resolve(system + ".fcl")).firstBlock();
    }

    private static CompiledBlock bundled(String system) {
        return RuleFiles.bundled(system + ".fcl").firstBlock();
    }

    /** Max |ours − reference| over all rows and outputs, and how many values are bit-identical. */
    private static double[] compare(CompiledBlock block, CogMode mode, ReferenceData.Csv ref) {
        FuzzyEvaluator e = block.newEvaluator(mode);
        int d = ref.column("distance");
        int a = ref.column("angle");
        double maxErr = 0;
        int identical = 0;
        int values = 0;
        for (double[] row : ref.rows()) {
            e.setInput(block.inputIndex("distance"), row[d]);
            e.setInput(block.inputIndex("angle"), row[a]);
            e.evaluate();
            for (OutputVariable ov : block.outputs()) {
                double expected = row[ref.column(ov.name())];
                double actual = e.output(block.outputIndex(ov.name()));
                double err = Math.abs(actual - expected);
                maxErr = Double.isNaN(err) ? Double.POSITIVE_INFINITY : Math.max(maxErr, err);
                if (Double.doubleToLongBits(actual) == Double.doubleToLongBits(expected)) {
                    identical++;
                }
                values++;
            }
        }
        return new double[] {maxErr, identical, values};
    }

    @ParameterizedTest
    @CsvSource({"ballPassing, 5913", "avoidCollision, 14746"})
    void exactModeEqualsTheExactCentroids(String system, int values) throws IOException {
        ReferenceData.Csv ref = ReferenceData.csv(system + "_exact.csv");
        for (CompiledBlock block : List.of(reference(system), bundled(system))) {
            double[] r = compare(block, CogMode.EXACT, ref);
            assertThat(r[2]).isEqualTo(values);
            assertThat(r[0]).as("max error of %s exact", system).isLessThanOrEqualTo(1e-9);
        }
    }

    @ParameterizedTest
    @CsvSource({"ballPassing, 5913", "avoidCollision, 14746"})
    void compatibleModeMatchesJFuzzyLogicBitForBit(String system, int values) throws IOException {
        ReferenceData.Csv ref = ReferenceData.csv(system + "_jfl.csv");
        for (CompiledBlock block : List.of(reference(system), bundled(system))) {
            double[] r = compare(block, CogMode.JFL, ref);
            assertThat(r[2]).isEqualTo(values);
            assertThat(r[0]).as("max error of %s jfl", system).isLessThanOrEqualTo(1e-9);
            assertThat(r[1]).as("bit-identical values of %s jfl", system).isEqualTo(values);
        }
    }

    @ParameterizedTest
    @CsvSource({"ballPassing", "avoidCollision"})
    void ruleDegreesEqualJFuzzyLogics(String system) throws IOException {
        ReferenceData.Csv ref = ReferenceData.csv(system + "_jfl_dos.csv");
        CompiledBlock block = bundled(system);
        List<RuleInfo> rules = block.rules();
        assertThat(ref.header().subList(2, ref.header().size()))
                .containsExactlyElementsOf(rules.stream().map(RuleInfo::qualifiedName).toList());
        for (CogMode mode : CogMode.values()) {
            FuzzyEvaluator e = block.newEvaluator(mode);
            for (double[] row : ref.rows()) {
                e.setInput(0, row[0]);
                e.setInput(1, row[1]);
                e.evaluate();
                for (int r = 0; r < rules.size(); r++) {
                    assertThat(e.ruleDegree(r)).as("%s at (%s, %s)", rules.get(r).qualifiedName(), row[0], row[1])
                            .isEqualTo(row[2 + r]);
                }
            }
        }
    }

    @Test
    void theDesignsWorkedValuesHold() {
        FuzzyEvaluator exact = bundled("ballPassing").newEvaluator();
        FuzzyEvaluator jfl = bundled("ballPassing").newEvaluator(CogMode.JFL);
        for (FuzzyEvaluator e : List.of(exact, jfl)) {
            e.setVariable("distance", 4.0);
            e.setVariable("angle", 30.0);
            e.evaluate();
            assertThat(e.getVariable("turn")).isCloseTo(21.4286, within(0.0005));
            assertThat(Math.toRadians(e.getVariable("turn"))).isCloseTo(0.3740, within(0.0001));
        }
        // by hand: distance 4: close 1, veryClose 0, mediumDis 1/3; angle 30: small 0, medium 1, large 0.
        // rule 8 close∧medium → sharp 1; rule 13 mediumDis∧medium → medium 1/3.
        // area(sharp clipped at 1) = 1, centroid 25; area(medium clipped at 1/3) = 2·(1/3) − (1/3)² = 5/9, centroid 15.
        // COG = (25·1 + 15·5/9) / (1 + 5/9) = (25 + 75/9) / (14/9) = 300/14 = 150/7.
        assertThat(exact.getVariable("turn")).isCloseTo(150.0 / 7, within(1e-12));
        assertThat(jfl.getVariable("turn")).isEqualTo(21.428193664013467);

        for (FuzzyEvaluator e : List.of(exact, jfl)) {
            e.setVariable("distance", 7.0);
            e.setVariable("angle", 50.0);
            e.evaluate();
            assertThat(e.getVariable("turn")).isCloseTo(12.3529, within(0.0005));
            assertThat(Math.toRadians(e.getVariable("turn"))).isCloseTo(0.2156, within(0.0001));
        }
        // distance 7: mediumDis 1, far 1/3, close 0; angle 50: medium 2/3, large 1.
        // medium∧mediumDis → mediumTurn 2/3; large∧mediumDis → smallTurn 1; medium∧far → smallTurn 1/3;
        // large∧far → smallTurn 1/3. smallTurn at 1 (area 1, centroid 10), mediumTurn at 2/3 (area 8/9, centroid 15).
        // COG = (10 + 15·8/9) / (17/9) = (90 + 120) / 17 = 210/17.
        assertThat(exact.getVariable("turn")).isCloseTo(210.0 / 17, within(1e-12));
        assertThat(jfl.getVariable("turn")).isEqualTo(12.352885201313647);
    }

    /** testdata/README.md: jFuzzyLogic's error against the exact centroid is up to 0.055°, 0.42° and 0.001. */
    @ParameterizedTest
    @CsvSource({"ballPassing, turn, 0.05, 0.056", "avoidCollision, turn, 0.4, 0.43", "avoidCollision, speed, 0.0009, 0.0011"})
    void theModesDifferByJFuzzyLogicsMeasuredError(String system, String output, double atLeast, double atMost)
            throws IOException {
        CompiledBlock block = bundled(system);
        FuzzyEvaluator exact = block.newEvaluator(CogMode.EXACT);
        FuzzyEvaluator jfl = block.newEvaluator(CogMode.JFL);
        int o = block.outputIndex(output);
        double max = 0;
        for (double[] row : ReferenceData.csv(system + "_exact.csv").rows()) {
            for (FuzzyEvaluator e : List.of(exact, jfl)) {
                e.setInput(0, row[0]);
                e.setInput(1, row[1]);
                e.evaluate();
            }
            max = Math.max(max, Math.abs(exact.output(o) - jfl.output(o)));
        }
        assertThat(max).isBetween(atLeast, atMost);
    }
}
