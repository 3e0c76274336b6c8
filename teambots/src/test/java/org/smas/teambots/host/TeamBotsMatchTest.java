package org.smas.teambots.host;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.ProtocolCodec;
import org.smas.protocol.Side;
import org.smas.sim.play.Match;
import org.smas.sim.play.MatchSetup;
import org.smas.sim.play.TeamKind;
import org.smas.sim.record.MatchLogReader;
import org.smas.sim.replay.ReplayReport;
import org.smas.sim.replay.ReplayVerifier;
import org.smas.sim.team.HostedTeams;
import org.smas.sim.team.TeamRoster;
import org.smas.sim.world.World;
import org.smas.teambots.Teams;

/** Our TeamBots teams in the simulator: whole matches, side isolation, reproducible randomness. */
class TeamBotsMatchTest {

    @TempDir
    Path dir;

    @ParameterizedTest
    @ValueSource(strings = {Teams.MAN_MARKING, Teams.FAST_BREAK, Teams.PACKED_DEFENCE})
    void eachOwnTeamPlaysAMatchAgainstDmodOnEitherSide(String className) throws Exception {
        for (Side side : Side.values()) {
            TeamBotsMatch.Result r = new TeamBotsMatch(Teams.own(className), side, TeamKind.DMOD, 11, 1).play(null);
            assertThat(r.ticks()).isEqualTo(2400);
            assertThat(r.failures()).isZero();
            assertThat(r.displayStrings()).doesNotContain("blank");
        }
    }

    @Test
    void twoRunsOfATeamCallingMathRandomWriteTheSameRecordAndItReplaysWithoutTheTeam() throws Exception {
        Path a = dir.resolve("a.log");
        Path b = dir.resolve("b.log");
        new TeamBotsMatch(Teams.own(Teams.FAST_BREAK), Side.WEST, TeamKind.DMOD, 7, 1).play(a);
        Math.random(); // the JVM-wide generator moves on; the team's stream must not care
        new TeamBotsMatch(Teams.own(Teams.FAST_BREAK), Side.WEST, TeamKind.DMOD, 7, 1).play(b);
        assertThat(Files.readAllBytes(a)).isEqualTo(Files.readAllBytes(b));
        assertThat(Files.readAllLines(a)).as("the record names the hosted team")
                .contains("# west_team=teambots:" + Teams.FAST_BREAK);
        Path c = dir.resolve("c.log");
        new TeamBotsMatch(Teams.own(Teams.FAST_BREAK), Side.WEST, TeamKind.DMOD, 8, 1).play(c);
        assertThat(Files.readAllBytes(c)).isNotEqualTo(Files.readAllBytes(a));
        try (MatchLogReader reader = MatchLogReader.open(a)) {
            ReplayReport report = new ReplayVerifier(new ProtocolCodec(), TeamRoster::of).verify(reader, null);
            assertThat(report.divergence()).isNull();
        }
    }

    @Test
    void eachSideHasItsOwnStaticState() throws Exception {
        // FastBreak keeps the side it attacks in a static field, written by every robot in Configure
        String team = "teambots:" + Teams.FAST_BREAK;
        List<String> console = new ArrayList<>();
        MatchSetup setup = new MatchSetup(5, 0.05, MatchSetup.DEFAULT_TICK_MS, TeamKind.REMOTE, TeamKind.REMOTE, true);
        HostedTeams hosted = HostedTeams.of(team, team, Teams.FOLDER.toString(), console::add);
        Match match = new Match(setup, hosted.over(setup, TeamRoster.of(setup, null)));
        match.playToEnd();
        hosted.finish();
        for (int i = 0; i < ObjectIds.TEAM_SIZE; i++) {
            assertThat(match.displayString(World.indexOf(ObjectIds.WEST_FIRST + i))).startsWith("W-");
            assertThat(match.displayString(World.indexOf(ObjectIds.EAST_FIRST + i))).startsWith("E-");
        }
        assertThat(console).isEmpty();
    }
}
