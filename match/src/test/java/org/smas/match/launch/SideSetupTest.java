package org.smas.match.launch;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.smas.protocol.CoordinationMode;
import org.smas.sim.play.TeamKind;

/** One way to write a side, for every command. */
class SideSetupTest {

    @Test
    void theTeamsAndTheirOptionsAreRead() {
        SideSetup coached = SideSetup.parse("coached", CoordinationMode.SYNCHRONIZED);
        assertThat(coached.kind()).isEqualTo(TeamKind.REMOTE);
        assertThat(coached.mode()).isEqualTo(CoordinationMode.SYNCHRONIZED);
        assertThat(coached.coachArgs()).isEmpty();
        assertThat(SideSetup.parse("remote", CoordinationMode.SEQUENTIAL).mode()).isEqualTo(CoordinationMode.SEQUENTIAL);
        assertThat(SideSetup.parse(" baseline ", CoordinationMode.SYNCHRONIZED)).isEqualTo(SideSetup.of(TeamKind.BASELINE));
        assertThat(SideSetup.parse("dmod", CoordinationMode.SYNCHRONIZED)).isEqualTo(SideSetup.of(TeamKind.DMOD));
        assertThat(SideSetup.parse("coached:--pass-policy=design", CoordinationMode.SYNCHRONIZED).coachArgs())
                .containsExactly("--pass-policy=design");
        assertThat(SideSetup.parse("coached --pass-policy design --supporters 2", CoordinationMode.SYNCHRONIZED)
                .coachArgs()).containsExactly("--pass-policy", "design", "--supporters", "2");
    }

    @Test
    void theWrittenFormSplitsAtTheFirstColonOrSpace() {
        SideSetup.Written w = SideSetup.Written.of("coached:--hysteresis=1000");
        assertThat(w.team()).isEqualTo("coached");
        assertThat(w.options()).containsExactly("--hysteresis=1000");
        assertThat(SideSetup.Written.of("dmod").options()).isEmpty();
    }

    @ParameterizedTest
    @ValueSource(strings = {"", "martians", "dmod:--pass-policy=design", "baseline --supporters 1",
        "coached:--no-such-option", "coached --pass-policy nonsense", "coached:--supporters=lots", "teambots",
        "teambots:"})
    void aBadSideIsRefusedWithItsReason(String text) {
        assertThatThrownBy(() -> SideSetup.parse(text, CoordinationMode.SYNCHRONIZED))
                .isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("team")
                .satisfies(e -> assertThat(e.getMessage()).doesNotContain("\n"));
    }

    @Test
    void optionsNeedTheCoachedTeam() {
        assertThatThrownBy(() -> SideSetup.parse("dmod:--supporters=1", CoordinationMode.SYNCHRONIZED))
                .hasMessageContaining("options need the coached team");
    }

    @Test
    void onlyOneSideMayBeCoachedForNow() {
        MatchConfig c = MatchConfig.lockstep(1, 1, java.nio.file.Path.of("x"));
        assertThat(c.coachedSide()).isEqualTo(org.smas.protocol.Side.WEST);
        MatchConfig east = c.with(b -> b.west(SideSetup.of(TeamKind.BASELINE))
                .east(SideSetup.of(TeamKind.REMOTE)));
        assertThat(east.coachedSide()).isEqualTo(org.smas.protocol.Side.EAST);
        assertThat(east.with(b -> b.coachArgs(List.of("--supporters", "1"))).east().coachArgs())
                .containsExactly("--supporters", "1");
        assertThat(c.with(b -> b.west(SideSetup.of(TeamKind.DMOD))).coachedSide()).isNull();
    }
}
