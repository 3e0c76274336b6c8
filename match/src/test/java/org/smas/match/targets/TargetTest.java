package org.smas.match.targets;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;
import org.smas.match.targets.Target.Direction;

class TargetTest {

    @Test
    void anUpperLimitIsMetAtOrBelowItAndMissedAbove() {
        Target t = Targets.RESPONSE_P50;
        assertThat(t.verdict(0.499)).isEqualTo("met");
        assertThat(t.verdict(0.5)).isEqualTo("met");
        assertThat(t.verdict(0.501)).isEqualTo("missed");
        assertThat(t.judged(1.139)).isEqualTo("target ≤ 0.5 ms — **missed**");
    }

    @Test
    void aLowerLimitIsMetAtOrAboveItAndMissedBelow() {
        Target t = Targets.PASS_SUCCESS;
        assertThat(t.verdict(89.9)).isEqualTo("missed");
        assertThat(t.verdict(90.0)).isEqualTo("met");
        assertThat(t.verdict(94.5)).isEqualTo("met");
        assertThat(t.judged(94.5)).isEqualTo("target ≥ 90 % — **met**");
        assertThat(Targets.GOAL_RATIO.text()).isEqualTo("≥ 1.25×");
        assertThat(Targets.GOAL_RATIO.met(1.2499)).isFalse();
        assertThat(Targets.GOAL_RATIO.met(1.25)).isTrue();
    }

    @Test
    void aStrictLowerLimitIsMissedAtTheThreshold() {
        Target t = new Target("margin", 0, " goals", Direction.ABOVE);
        assertThat(t.verdict(0.0)).isEqualTo("missed");
        assertThat(t.verdict(0.01)).isEqualTo("met");
        assertThat(t.verdict(-0.01)).isEqualTo("missed");
    }

    @Test
    void aMissingFigureIsNeitherMetNorMissed() {
        assertThat(Targets.WINS.met(Double.NaN)).isFalse();
        assertThat(Targets.WINS.verdict(Double.NaN)).isEqualTo("no figure");
        assertThat(Targets.WINS.judged(Double.NaN)).isEqualTo("target ≥ 70 % of matches — **no figure**");
    }
}
