package org.smas.match.targets;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.Arguments;
import org.junit.jupiter.params.provider.MethodSource;
import org.smas.match.targets.Target.Direction;

class TargetTest {

    static Stream<Arguments> figuresAroundThresholds() {
        Target strict = new Target("margin", 0, " goals", Direction.ABOVE);
        return Stream.of(
                // an upper limit: met at or below it, missed above
                Arguments.of(Targets.RESPONSE_P50, 0.499, "met"),
                Arguments.of(Targets.RESPONSE_P50, 0.5, "met"),
                Arguments.of(Targets.RESPONSE_P50, 0.501, "missed"),
                // a lower limit: met at or above it, missed below
                Arguments.of(Targets.PASS_SUCCESS, 89.9, "missed"),
                Arguments.of(Targets.PASS_SUCCESS, 90.0, "met"),
                Arguments.of(Targets.GOAL_RATIO, 1.2499, "missed"),
                Arguments.of(Targets.GOAL_RATIO, 1.25, "met"),
                // a strict lower limit: missed at the threshold itself
                Arguments.of(strict, -0.01, "missed"),
                Arguments.of(strict, 0.0, "missed"),
                Arguments.of(strict, 0.01, "met"),
                // nothing measured: neither met nor missed
                Arguments.of(Targets.WINS, Double.NaN, "no figure"));
    }

    @ParameterizedTest
    @MethodSource("figuresAroundThresholds")
    void aFigureIsJudgedByTheSideOfTheThresholdItFallsOn(Target target, double figure, String verdict) {
        assertThat(target.verdict(figure)).isEqualTo(verdict);
        assertThat(target.met(figure)).isEqualTo(verdict.equals("met"));
    }

    @Test
    void aReportPrintsTheTargetBesideItsVerdict() {
        assertThat(Targets.RESPONSE_P50.judged(1.139)).isEqualTo("target ≤ 0.5 ms — **missed**");
        assertThat(Targets.PASS_SUCCESS.judged(94.5)).isEqualTo("target ≥ 90 % — **met**");
        assertThat(Targets.GOAL_RATIO.text()).isEqualTo("≥ 1.25×");
        assertThat(Targets.WINS.judged(Double.NaN)).isEqualTo("target ≥ 70 % of matches — **no figure**");
    }
}
