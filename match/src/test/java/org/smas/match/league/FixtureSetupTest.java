package org.smas.match.league;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.smas.match.MatchEngineKind;
import org.smas.match.launch.MatchConfig;
import org.smas.protocol.Side;
import org.smas.sim.ClockMode;
import org.smas.sim.play.TeamKind;

class FixtureSetupTest {
    /** Our own API teams, compiled by the teambots module into its target/teams (an upstream module of match). */
    private static final String TEAMS = Path.of("..", "teambots", "target", "teams").toAbsolutePath().normalize()
            .toString();

    private final List<LeagueTeam> t = LeaguePlanTest.teams("coached:--pass-policy=design", "baseline", "dmod",
            "teambots:smasteams.FastBreak", "teambots:smasteams.ManMarking", "baseline:--mode=sequential",
            "teambots:smasteams.NoSuchTeam");

    private Fixture f(int west, int east) {
        return new Fixture(7, t.get(west), t.get(east), 2);
    }

    @Test
    void builtInFixturesBecomeTheMatchConfigurationOfTheirTeams() {
        MatchConfig c = FixtureSetup.config(f(0, 2), Path.of("logs"), null);
        assertThat(c.west().kind()).isEqualTo(TeamKind.REMOTE);
        assertThat(c.east().kind()).isEqualTo(TeamKind.DMOD);
        assertThat(c.west().coachArgs()).containsExactly("--pass-policy", "design");
        assertThat(c.game().seed()).isEqualTo(7);
        assertThat(c.game().minutes()).isEqualTo(2);
        assertThat(c.game().clock()).isEqualTo(ClockMode.LOCKSTEP);
        MatchConfig d = FixtureSetup.config(f(2, 1), Path.of("logs"), null);
        assertThat(d.west().kind()).isEqualTo(TeamKind.DMOD);
        assertThat(d.east().kind()).isEqualTo(TeamKind.BASELINE);
        assertThat(d.west().coachArgs()).isEmpty();
    }

    @Test
    void teamBotsFixturesNameTheirClassAndTheTeamPath() {
        MatchConfig c = FixtureSetup.config(f(3, 0), Path.of("logs"), TEAMS);
        assertThat(c.west().teamBots()).isEqualTo("smasteams.FastBreak");
        assertThat(c.teamBotsSides()).containsExactly(Side.WEST);
        assertThat(c.coachedSide()).isEqualTo(Side.EAST);
        assertThat(c.east().coachArgs()).containsExactly("--pass-policy", "design");
        assertThat(c.game().teamPath()).isEqualTo(TEAMS);
        assertThat(FixtureSetup.config(f(3, 4), Path.of("logs"), TEAMS).teamBotsSides())
                .containsExactly(Side.WEST, Side.EAST);
    }

    @Test
    void whatTheEnginesCannotPlayIsRefusedNamingThePair() {
        MatchEngineKind in = MatchEngineKind.INPROC;
        for (int[] ok : new int[][] {{0, 1}, {1, 2}, {5, 2}, {3, 1}, {2, 3}, {3, 4}, {1, 0}, {0, 3}, {4, 0}, {3, 5}}) {
            assertThat(FixtureSetup.refusal(f(ok[0], ok[1]), in, TEAMS)).as(f(ok[0], ok[1]).pair()).isNull();
        }
        assertThat(FixtureSetup.refusal(f(0, 0), in, null)).as("coach against coach").isNull();
        assertThat(FixtureSetup.refusal(f(0, 0), MatchEngineKind.PROCESSES, null)).isNull();
        assertThat(FixtureSetup.refusal(f(3, 1), MatchEngineKind.PROCESSES, TEAMS)).as("hosted by the simulator")
                .isNull();
        assertThat(FixtureSetup.refusal(f(0, 1), MatchEngineKind.PROCESSES, null)).isNull();
        // a fixture's TeamBots teams are not loaded again here: the league loads each once, refusing one that does
        // not load or has no team path before any fixture (EngineMatchesTest)
        assertThat(FixtureSetup.refusal(f(6, 1), in, TEAMS)).isNull();
        assertThat(FixtureSetup.refusal(f(6, 1), MatchEngineKind.PROCESSES, TEAMS)).isNull();
    }
}
