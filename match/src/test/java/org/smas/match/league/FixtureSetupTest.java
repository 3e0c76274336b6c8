package org.smas.match.league;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.smas.match.MatchEngineKind;
import org.smas.match.launch.MatchConfig;
import org.smas.sim.ClockMode;
import org.smas.sim.play.MatchSetup;
import org.smas.sim.play.TeamKind;

class FixtureSetupTest {
    private final List<LeagueTeam> t = LeaguePlanTest.teams("coached:--pass-policy=design", "baseline", "dmod",
            "teambots:a.A", "teambots:b.B", "baseline:--mode=sequential");

    private Fixture f(int west, int east) {
        return new Fixture(7, t.get(west), t.get(east), 2);
    }

    @Test
    void builtInFixturesBecomeTheMatchConfigurationOfTheirTeams() {
        MatchConfig c = FixtureSetup.config(f(0, 2), Path.of("logs"));
        assertThat(c.west().kind()).isEqualTo(TeamKind.REMOTE);
        assertThat(c.east().kind()).isEqualTo(TeamKind.DMOD);
        assertThat(c.west().coachArgs()).containsExactly("--pass-policy", "design");
        assertThat(c.game().seed()).isEqualTo(7);
        assertThat(c.game().minutes()).isEqualTo(2);
        assertThat(c.game().clock()).isEqualTo(ClockMode.LOCKSTEP);
        MatchConfig d = FixtureSetup.config(f(2, 1), Path.of("logs"));
        assertThat(d.west().kind()).isEqualTo(TeamKind.DMOD);
        assertThat(d.east().kind()).isEqualTo(TeamKind.BASELINE);
        assertThat(d.west().coachArgs()).isEmpty();
    }

    @Test
    void teamBotsFixturesNameTheirTeamBotsSidesRemote() {
        MatchSetup s = FixtureSetup.teamBotsSetup(f(3, 2));
        assertThat(s.west()).isEqualTo(TeamKind.REMOTE);
        assertThat(s.east()).isEqualTo(TeamKind.DMOD);
        assertThat(FixtureSetup.teamBotsSetup(f(3, 4)).east()).isEqualTo(TeamKind.REMOTE);
        assertThat(s.seed()).isEqualTo(7);
        assertThat(s.lockstep()).isTrue();
    }

    @Test
    void whatTheEnginesCannotPlayYetIsRefusedNamingThePair() {
        MatchEngineKind in = MatchEngineKind.INPROC;
        assertThat(FixtureSetup.refusal(f(0, 1), in)).isNull();
        assertThat(FixtureSetup.refusal(f(1, 2), in)).isNull();
        assertThat(FixtureSetup.refusal(f(5, 2), in)).isNull();
        assertThat(FixtureSetup.refusal(f(3, 1), in)).isNull();
        assertThat(FixtureSetup.refusal(f(2, 3), in)).isNull();
        assertThat(FixtureSetup.refusal(f(3, 4), in)).isNull();
        assertThat(FixtureSetup.refusal(f(1, 0), in)).isNull();
        assertThat(FixtureSetup.refusal(f(0, 0), in)).as("coach against coach").isNull();
        assertThat(FixtureSetup.refusal(f(0, 0), MatchEngineKind.PROCESSES)).isNull();
        assertThat(FixtureSetup.refusal(f(0, 3), in)).endsWith("a TeamBots team cannot meet the coached team yet");
        assertThat(FixtureSetup.refusal(f(3, 5), in)).endsWith("a TeamBots team's opponent takes no options of its "
                + "own yet");
        assertThat(FixtureSetup.refusal(f(2, 5), in)).isNull();
        assertThat(FixtureSetup.refusal(f(3, 1), MatchEngineKind.PROCESSES)).endsWith("--engine inproc only yet");
        assertThat(FixtureSetup.refusal(f(0, 1), MatchEngineKind.PROCESSES)).isNull();
    }
}
