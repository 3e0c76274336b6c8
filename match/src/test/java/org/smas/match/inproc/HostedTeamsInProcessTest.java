package org.smas.match.inproc;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import com.fasterxml.jackson.databind.JsonNode;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.smas.match.MatchEngineKind;
import org.smas.match.launch.MatchConfig;
import org.smas.match.launch.SideSetup;
import org.smas.protocol.CoordinationMode;
import org.smas.sim.team.HostedTeams;

/** TeamBots teams ({@code teambots:CLASS}) on either side of an in-process match, against the coached team too. */
class HostedTeamsInProcessTest {
    private static final double MINUTES = 0.2;
    /** Our own API teams, compiled by the teambots module into its target/teams (an upstream module of match). */
    private static final Path TEAMS = Path.of("..", "teambots", "target", "teams").toAbsolutePath().normalize();

    @TempDir
    Path tmp;

    private MatchConfig config(String west, String east, String name) {
        assertThat(TEAMS.resolve("smasteams")).as("the teambots module's teams are built").isDirectory();
        return MatchConfig.lockstep(9, MINUTES, tmp.resolve(name))
                .with(b -> b.west(SideSetup.parse(west, CoordinationMode.SYNCHRONIZED))
                .east(SideSetup.parse(east, CoordinationMode.SYNCHRONIZED))
                .teamPath(TEAMS.toString())).withRecord(tmp.resolve(name + ".log"));
    }

    @ParameterizedTest
    @CsvSource({"teambots:smasteams.FastBreak,coached", "coached,teambots:smasteams.ManMarking",
        "teambots:smasteams.PackedDefence,dmod", "baseline,teambots:smasteams.FastBreak",
        "teambots:smasteams.ManMarking,teambots:smasteams.FastBreak"})
    void aTeamBotsTeamPlaysEitherSideTheSameTwice(String west, String east) throws Exception {
        JsonNode s = InProcessMatch.play(config(west, east, "a")).summary();
        InProcessMatch.play(config(west, east, "b"));
        assertThat(s.path("ticks").asLong()).isEqualTo(Math.round(MINUTES * 60 * 40));
        assertThat(s.path("west").asText()).isEqualTo(west.equals("coached") ? "remote" : west);
        assertThat(s.path("east").asText()).isEqualTo(east.equals("coached") ? "remote" : east);
        assertThat(s.path("late_or_missing_actions").asLong()).as("nobody waits for the TeamBots robots").isZero();
        List<String> header = Files.readAllLines(tmp.resolve("a.log")).stream().takeWhile(l -> l.startsWith("#")).toList();
        assertThat(header).as("the simulator sees a TeamBots side as remote: its commands are in the record")
                .contains("# west=" + (west.startsWith("baseline") ? "baseline" : "remote"));
        // and the record names the team that played it, and only for a hosted side
        for (String[] side : new String[][] {{"west", west}, {"east", east}}) {
            if (side[1].startsWith("teambots:")) {
                assertThat(header).contains("# " + side[0] + "_team=" + side[1]);
            } else {
                assertThat(header).noneMatch(l -> l.startsWith("# " + side[0] + "_team="));
            }
        }
        assertThat(Files.readAllBytes(tmp.resolve("a.log"))).isEqualTo(Files.readAllBytes(tmp.resolve("b.log")));
        assertThat(tmp.resolve("a").resolve(HostedTeams.CONSOLE_LOG)).exists();
    }

    @Test
    void aTeamsConsoleOutputGoesToTheConsoleFileOfTheMatchsLogFolder() throws Exception {
        InProcessMatch.play(config("teambots:smasteams.Commentator", "teambots:smasteams.FastBreak", "c"));
        List<String> lines = Files.readAllLines(tmp.resolve("c").resolve(HostedTeams.CONSOLE_LOG));
        // System.out at the kick-off, System.err at the final whistle, each robot of the side in id order
        assertThat(lines).hasSize(10);
        assertThat(lines.subList(0, 5)).allMatch(l -> l.matches("west: robot [0-4]: kick-off"));
        assertThat(lines.subList(5, 10)).allMatch(l -> l.matches("west: robot [0-4]: final whistle at 11975 ms"));
    }

    @Test
    void aTeamThatCannotLoadIsRefusedBeforeAnythingStarts() {
        MatchConfig missing = config("teambots:smasteams.NoSuchTeam", "dmod", "m");
        assertThatThrownBy(() -> MatchEngineKind.INPROC.check(missing)).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("smasteams.NoSuchTeam").hasMessageContaining("refused before kick-off");
        MatchConfig noPath = missing.with(b -> b.teamPath(null));
        assertThatThrownBy(() -> MatchEngineKind.INPROC.check(noPath)).hasMessageContaining("--team-path");
        // the processes engine's simulator hosts the team: refused the same way, before any process starts
        assertThatThrownBy(() -> MatchEngineKind.PROCESSES.check(missing)).hasMessageContaining("smasteams.NoSuchTeam")
                .hasMessageContaining("refused before kick-off");
        MatchEngineKind.PROCESSES.check(config("teambots:smasteams.FastBreak", "dmod", "p"));
        assertThatThrownBy(() -> SideSetup.parse("teambots:", CoordinationMode.SYNCHRONIZED))
                .hasMessageContaining("teambots:CLASS");
        assertThatThrownBy(() -> SideSetup.parse("teambots:a b", CoordinationMode.SYNCHRONIZED))
                .hasMessageContaining("teambots:CLASS");
    }
}
