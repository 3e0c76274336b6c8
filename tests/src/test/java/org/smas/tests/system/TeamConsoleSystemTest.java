package org.smas.tests.system;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestInfo;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.extension.ExtendWith;
import org.smas.match.MatchEngineKind;
import org.smas.match.launch.MatchConfig;
import org.smas.match.launch.SideSetup;
import org.smas.protocol.CoordinationMode;
import org.smas.sim.team.HostedTeams;

/**
 * A hosted TeamBots team's console output (its System.out and System.err) goes to the same file of the match's log
 * folder on both engines: {@code teambots-console.log}, written by the simulator process as by the in-process one.
 */
@Tag("system")
@Timeout(value = 3, unit = TimeUnit.MINUTES)
@ExtendWith(KeepLogsOnFailure.class)
class TeamConsoleSystemTest {

    @Test
    void aTeamsConsoleLinesLandInTheMatchsLogFolderOnBothEngines(TestInfo info) throws Exception {
        Path dir = SystemLogs.fresh(info);
        MatchConfig base = MatchConfig.lockstep(3, 0.1, dir).with(b -> b
                .west(SideSetup.parse("dmod", CoordinationMode.SYNCHRONIZED))
                .east(SideSetup.parse("teambots:smasteams.Commentator", CoordinationMode.SYNCHRONIZED))
                .teamPath(TeamBotsRcsSystemTest.TEAMS.toString()));
        SystemMatches.play(base.withLogDir(dir.resolve("processes")));
        MatchEngineKind.INPROC.runner().play(base.withLogDir(dir.resolve("inproc")));

        List<String> processes = Files.readAllLines(dir.resolve("processes").resolve(HostedTeams.CONSOLE_LOG));
        // System.out at the kick-off, System.err at the final whistle, for each of the side's five robots
        assertThat(processes).hasSize(10);
        assertThat(processes.subList(0, 5)).allMatch(l -> l.matches("east: robot [0-4]: kick-off"));
        assertThat(processes.subList(5, 10)).allMatch(l -> l.matches("east: robot [0-4]: final whistle at \\d+ ms"));
        assertThat(Files.readAllLines(dir.resolve("inproc").resolve(HostedTeams.CONSOLE_LOG))).isEqualTo(processes);
        assertThat(Files.readString(dir.resolve("processes").resolve("sim.log")))
                .as("not in the simulator's own log").doesNotContain("kick-off");
    }
}
