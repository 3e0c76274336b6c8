package org.smas.transport.fault;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.time.Duration;
import org.junit.jupiter.api.Test;

class FaultSpecTest {

    @Test
    void parsesTheLauncherExample() {
        FaultSpec s = FaultSpec.parse("loss=0.2,delay=5ms,jitter=3ms,dup=0.01,reorder=0.01");
        assertThat(s.loss()).isEqualTo(0.2);
        assertThat(s.delay()).isEqualTo(Duration.ofMillis(5));
        assertThat(s.jitter()).isEqualTo(Duration.ofMillis(3));
        assertThat(s.dup()).isEqualTo(0.01);
        assertThat(s.reorder()).isEqualTo(0.01);
        assertThat(s.isNone()).isFalse();
    }

    @Test
    void acceptsSubsetsUnitsPercentagesAndNone() {
        assertThat(FaultSpec.parse("delay=500us").delay()).isEqualTo(Duration.ofNanos(500_000));
        assertThat(FaultSpec.parse(" loss = 20% ").loss()).isEqualTo(0.2);
        assertThat(FaultSpec.parse("jitter=0.5s").jitter()).isEqualTo(Duration.ofMillis(500));
        assertThat(FaultSpec.parse("delay=0").delay()).isZero();
        assertThat(FaultSpec.parse("none")).isEqualTo(FaultSpec.NONE);
        assertThat(FaultSpec.parse("")).isEqualTo(FaultSpec.NONE);
        assertThat(FaultSpec.parse(null).isNone()).isTrue();
    }

    @Test
    void printsAFormItReadsBack() {
        FaultSpec s = FaultSpec.parse("loss=0.25,delay=5ms,jitter=3ms,dup=0.5,reorder=0.125");
        assertThat(FaultSpec.parse(s.toString())).isEqualTo(s);
        assertThat(FaultSpec.NONE.toString()).isEqualTo("none");
    }

    @Test
    void badSpecsFailWithAMessageNamingTheItem() {
        assertThatThrownBy(() -> FaultSpec.parse("lose=0.2")).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("unknown key 'lose'").hasMessageContaining("loss, delay");
        assertThatThrownBy(() -> FaultSpec.parse("loss=1.5")).hasMessageContaining("loss must be a probability");
        assertThatThrownBy(() -> FaultSpec.parse("loss=abc")).hasMessageContaining("loss=abc");
        assertThatThrownBy(() -> FaultSpec.parse("delay=5")).hasMessageContaining("needs a unit");
        assertThatThrownBy(() -> FaultSpec.parse("delay=-5ms")).hasMessageContaining("delay");
        assertThatThrownBy(() -> FaultSpec.parse("delay=1h")).hasMessageContaining("delay=1h");
        assertThatThrownBy(() -> FaultSpec.parse("loss")).hasMessageContaining("not KEY=VALUE");
        assertThatThrownBy(() -> FaultSpec.parse("jitter=NaNms")).hasMessageContaining("jitter");
    }

    @Test
    void streamSeedsDifferByStreamAndRun() {
        assertThat(FaultSpec.streamSeed(1, "vision")).isNotEqualTo(FaultSpec.streamSeed(1, "actions"));
        assertThat(FaultSpec.streamSeed(1, "vision")).isNotEqualTo(FaultSpec.streamSeed(2, "vision"));
        assertThat(FaultSpec.streamSeed(7, "vision")).isEqualTo(FaultSpec.streamSeed(7, "vision"));
    }
}
