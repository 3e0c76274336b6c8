package org.smas.transport.fault;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;

/** The default build's share of the fuzzing; {@code scripts/fuzz} runs a million and more. */
class DecoderFuzzerTest {

    @Test
    @Timeout(120)
    void randomAndMutatedInputsAreDecodedOrRefusedWithAProtocolErrorOnly() {
        DecoderFuzzer.Result r = DecoderFuzzer.runParallel(20_000, 11, 2);
        assertThat(r.findings()).isEmpty();
        assertThat(r.unexpected()).isZero();
        assertThat(r.decoded() + r.refused()).isEqualTo(20_000);
        // the mutations must keep some inputs valid, or only the first checks of the decoder would be tried
        assertThat(r.decoded()).isGreaterThan(500);
        assertThat(r.refused()).isGreaterThan(5_000);
    }
}
