package org.smas.match.tournament;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.smas.protocol.CoordinationMode;
import org.smas.sim.play.TeamKind;
import picocli.CommandLine;

class TeamSpecTest {

    private static TeamOptions common(String... args) {
        TeamOptions o = new TeamOptions();
        new CommandLine(o).parseArgs(args);
        return o;
    }

    @Test
    void aBareTeamTakesTheCommonOptions() {
        TeamSpec t = TeamSpec.parse("coached", common("--pass-policy", "smart", "--mode", "sequential"));
        assertThat(t.label()).isEqualTo("coached");
        assertThat(t.west()).isEqualTo(TeamKind.REMOTE);
        assertThat(t.mode()).isEqualTo(CoordinationMode.SEQUENTIAL);
        assertThat(t.coachArgs()).containsExactly("--pass-policy", "smart");
        assertThat(t.slug()).isEqualTo("coached");
    }

    @Test
    void aSidesOwnOptionsReplaceTheCommonOnesOfTheSameName() {
        TeamSpec t = TeamSpec.parse("coached --pass-policy smart --hysteresis 4",
                common("--pass-policy", "design", "--pass-timeout-frames", "80"));
        assertThat(t.coachArgs()).containsExactly("--pass-timeout-frames", "80", "--pass-policy", "smart",
                "--hysteresis", "4");
        assertThat(t.label()).isEqualTo("coached --pass-policy smart --hysteresis 4");
        assertThat(t.slug()).isEqualTo("coached_pass-policy_smart_hysteresis_4");
    }

    @Test
    void theColonFormIsOneOption() {
        TeamSpec t = TeamSpec.parse("coached:--hysteresis=1000", common());
        assertThat(t.coachArgs()).containsExactly("--hysteresis", "1000");
        assertThat(t.label()).isEqualTo("coached --hysteresis=1000");
        assertThat(t.slug()).isEqualTo("coached_hysteresis-1000");
    }

    @Test
    void uncoachedTeamsTakeNoCoachOptions() {
        TeamSpec b = TeamSpec.parse("baseline", common("--pass-policy", "smart"));
        assertThat(b.west()).isEqualTo(TeamKind.BASELINE);
        assertThat(b.coachArgs()).isEmpty();
        assertThatThrownBy(() -> TeamSpec.parse("dmod --hysteresis 3", common()))
                .hasMessageContaining("coach options need the coached team");
    }

    @Test
    void remoteIsTheCoachedTeam() {
        TeamSpec t = TeamSpec.parse("remote", common());
        assertThat(t.label()).isEqualTo("coached");
        assertThat(t.sameTeamAs(TeamSpec.parse("coached", common()))).isTrue();
        assertThat(t.sameTeamAs(TeamSpec.parse("coached --mode sequential", common()))).isFalse();
    }

    @Test
    void aTeamReadsBackFromItsJson() {
        TeamSpec t = TeamSpec.parse("coached --pass-policy smart --mode sequential", common("--faults", "loss=0.1"));
        assertThat(TeamSpec.fromJson(t.toJson())).isEqualTo(t);
    }

    @Test
    void badSidesAreRefused() {
        for (String s : List.of("striker", "coached --bogus 1", "coached --pass-policy", "coached --mode diagonal",
                "coached --faults nonsense", "coached --coach-arg=--no-such")) {
            assertThatThrownBy(() -> TeamSpec.parse(s, common())).as(s).isInstanceOf(IllegalArgumentException.class);
        }
    }
}
