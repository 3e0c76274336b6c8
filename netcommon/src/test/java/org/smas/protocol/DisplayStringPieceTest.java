package org.smas.protocol;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.smas.auth.ActionSigner;
import org.smas.auth.ActionVerifier;
import org.smas.auth.ActionVerifier.Verdict;
import org.smas.auth.TeamSecret;

/** The {@code DS} piece of a long-form action: a TeamBots robot's label, carried exactly and only when given. */
class DisplayStringPieceTest {
    private static final TeamSecret SECRET = TeamSecret.of("team-7-secret");
    private final ProtocolCodec codec = new ProtocolCodec();
    private final RobotAction plain = new RobotAction(4, 9, -1.5, 0.75, ActionOp.MOVE_AND_KICK, 830, 7);

    private RobotAction wire(RobotAction a) throws ProtocolException {
        return (RobotAction) codec.decode(codec.encode(a));
    }

    @Test
    void anActionWithoutALabelHasNoPieceAndReadsBackWithout() throws ProtocolException {
        assertThat(codec.encode(plain)).isEqualTo("CH 7;TAG 4;ID 9 -1.5 0.75 11;DT 830;PS 7;");
        assertThat(wire(plain).displayString()).isNull();
        assertThat(wire(plain)).isEqualTo(plain);
    }

    @Test
    void aLabelTravelsAfterTheOtherExtensionsAndBeforeTheAuthentication() throws ProtocolException {
        RobotAction labelled = plain.withDisplayString("marks 1");
        assertThat(codec.encode(labelled)).isEqualTo("CH 7;TAG 4;ID 9 -1.5 0.75 11;DT 830;PS 7;DS marks 1;");
        assertThat(wire(labelled)).isEqualTo(labelled);
        RobotAction none = plain.withDisplayString("");
        assertThat(codec.encode(none)).isEqualTo("CH 7;TAG 4;ID 9 -1.5 0.75 11;DT 830;PS 7;DS;");
        assertThat(wire(none).displayString()).isEmpty();
        RobotAction signed = new ActionSigner(SECRET, 9, 100).sign(labelled);
        assertThat(codec.encode(signed)).matches(".*;DS marks 1;AU 100 1 [0-9a-f]{24};");
        assertThat(wire(signed)).isEqualTo(signed);
    }

    @ParameterizedTest
    @ValueSource(strings = {" keeper", "keeper ", "a  b", "50% ; done", "%3B", "   ", "~!@#$^&*()_+{}|:\"<>?`"})
    void labelsTheTextRulesWouldAlterComeBackExactly(String label) throws ProtocolException {
        RobotAction labelled = plain.withDisplayString(label);
        String text = codec.encode(labelled);
        assertThat(text).endsWith(";").doesNotContain("  ");
        assertThat(text.substring(text.indexOf("DS"), text.length() - 1)).doesNotContain(";");
        assertThat(wire(labelled).displayString()).isEqualTo(label);
    }

    @Test
    void theLabelIsCoveredByTheMac() {
        ActionVerifier sim = new ActionVerifier(SECRET);
        ActionSigner robot9 = new ActionSigner(SECRET, 9, 100);
        assertThat(sim.verify(robot9.sign(plain.withDisplayString("ball")))).isEqualTo(Verdict.NEW_PERMIT);
        RobotAction second = robot9.sign(plain.withDisplayString("keeper"));
        assertThat(sim.verify(second.withDisplayString("marks 2"))).isEqualTo(Verdict.BAD_MAC);
        assertThat(sim.verify(second.withDisplayString(null))).isEqualTo(Verdict.BAD_MAC);
        assertThat(sim.verify(second)).isEqualTo(Verdict.ACCEPTED);
    }

    @Test
    void theShortFormSkipsItAndBadPiecesAreRefused() throws ProtocolException {
        assertThat(codec.decode("CH 7;TAG 5;ID 6 2;DS keeper;")).isEqualTo(new CodedAction(5, 6, 2));
        assertThat(((RobotAction) codec.decode("CH 7;TAG 5;ID 6 0.0 1.0 10;DS  keeper ;")).displayString())
                .isEqualTo("keeper");
        assertThatThrownBy(() -> codec.decode("CH 7;TAG 5;ID 6 0.0 1.0 10;DS a;DS b;"))
                .isInstanceOf(ProtocolException.class).hasMessageContaining("DS appears twice");
        for (String bad : new String[] {"DS 5%;", "DS %4;", "DS %0A;", "DS %zz;"}) {
            assertThatThrownBy(() -> codec.decode("CH 7;TAG 5;ID 6 0.0 1.0 10;" + bad)).as(bad)
                    .isInstanceOf(ProtocolException.class);
        }
        assertThatThrownBy(() -> codec.encode(plain.withDisplayString("tab\there")))
                .isInstanceOf(IllegalArgumentException.class);
    }
}
