package org.smas.tests.system;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestInfo;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.extension.ExtendWith;

/**
 * {@code smas sim} runs the panel's jar (smas-ui.jar), headless or not, so that jar must host TeamBots teams by
 * itself: a side {@code teambots:CLASS} given to it plays, instead of "no host for teambots teams".
 */
@Tag("system")
@Timeout(value = 2, unit = TimeUnit.MINUTES)
@ExtendWith(KeepLogsOnFailure.class)
class SimJarSystemTest {

    @Test
    void thePanelsJarHostsATeamBotsTeam(TestInfo info) throws Exception {
        Path dir = SystemLogs.fresh(info);
        Path out = dir.resolve("sim.out");
        Path record = dir.resolve("match.log");
        List<String> cmd = List.of(SystemMatches.INSTALL.java().toString(), "-jar",
                SystemMatches.INSTALL.jar("ui").toString(), "--headless", "--clock", "lockstep", "--minutes", "0.05",
                "--no-secret", "--west", "dmod", "--east", "teambots:smasteams.FastBreak",
                "--team-path", TeamBotsRcsSystemTest.TEAMS.toString(),
                "--vision-port", "0", "--action-port", "0", "--record", record.toString());
        int exit = SystemMatches.run(cmd, out, Duration.ofSeconds(90), "smas-ui.jar --headless");
        String text = Files.readString(out);
        assertThat(exit).as(text).isZero();
        assertThat(text).contains("final score")
                .as("the start-up line names the hosted team").contains("match: dmod vs teambots:smasteams.FastBreak, ");
        // the hosted team played: its robots' labels (FastBreak shows E-def, E-fwd, E-gk) are in the record
        assertThat(Files.readAllLines(record)).contains("DS 0 11 E-def", "DS 0 15 E-gk")
                .as("the record names the hosted team").contains("# east_team=teambots:smasteams.FastBreak");
    }
}
