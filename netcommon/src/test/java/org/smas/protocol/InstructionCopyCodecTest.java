package org.smas.protocol;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.List;
import org.junit.jupiter.api.Test;

/** The coach's instruction copy to the simulator ({@code IC}, docs/PROTOCOL.md 3.10). */
class InstructionCopyCodecTest {
    private final ProtocolCodec codec = new ProtocolCodec();

    private static CoachInstruction pass() {
        return new CoachInstruction(12, 345, new TeamStrategy(5, 7),
                List.of(new PlayerInstruction(9, 3, 7), new PlayerInstruction(7, 5, 9)),
                List.of(new SupportSpot(8, 0.45, -0.3)));
    }

    @Test
    void roundTripsInCanonicalForm() throws Exception {
        InstructionCopy copy = new InstructionCopy(pass());
        String text = codec.encode(copy);
        assertThat(text).isEqualTo("CH 2;TAG 12;IC 345;GS 5 7;ID 9 3 7;ID 7 5 9;SP 8 0.45 -0.3;");
        assertThat(codec.decode(text)).isEqualTo(copy);
    }

    @Test
    void carriesItsSignature() throws Exception {
        InstructionCopy signed = new InstructionCopy(pass(), new ActionAuth(1765540000123L, 4, "0123456789abcdef01234567"));
        String text = codec.encode(signed);
        assertThat(text).endsWith(";AU 1765540000123 4 0123456789abcdef01234567;");
        assertThat(codec.decode(text)).isEqualTo(signed);
    }

    @Test
    void anEmptyAnswerIsACopyToo() throws Exception {
        InstructionCopy empty = (InstructionCopy) codec.decode("CH 2;TAG 3;IC 9;");
        assertThat(empty.frameTag()).isEqualTo(9);
        assertThat(empty.instruction().players()).isEmpty();
        assertThat(empty.instruction().team()).isNull();
    }

    @Test
    void skipsUnknownPiecesAndRefusesMalformedOnes() throws Exception {
        InstructionCopy c = (InstructionCopy) codec.decode("CH 2;TAG 3;IC 9;XY 1 2;GS 0 0");
        assertThat(c.instruction().team()).isEqualTo(new TeamStrategy(0, 0));
        assertThatThrownBy(() -> codec.decode("CH 2;TAG 3;IC -1;")).isInstanceOf(ProtocolException.class);
        assertThatThrownBy(() -> codec.decode("CH 2;TAG 3;IC 9;FR 9;")).hasMessageContaining("FR appears twice");
        assertThatThrownBy(() -> codec.decode("CH 2;TAG 3;IC 9;AU 1 1 zz;")).hasMessageContaining("hex");
        assertThatThrownBy(() -> codec.decode("CH 7;TAG 3;IC 9;")).isInstanceOf(ProtocolException.class);
    }

    @Test
    void anInstructionToRobotsIgnoresAnAuPiece() throws Exception {
        // AU belongs to copies; an RCS reading an instruction skips it like any unknown piece
        CoachInstruction c = (CoachInstruction) codec.decode("CH 2;TAG 3;FR 9;GS 0 0;AU 1 1 0123456789abcdef;");
        assertThat(c.team()).isEqualTo(new TeamStrategy(0, 0));
    }
}
