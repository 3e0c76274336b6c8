package org.smas.teambots.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.smas.teambots.OldTeamClasses;
import org.smas.teambots.Teams;
import picocli.CommandLine;

/** {@code smas teambots}: exit codes and what it prints. */
class TeamBotsMainTest {

    @TempDir
    Path dir;

    private final StringWriter out = new StringWriter();
    private final StringWriter err = new StringWriter();

    private int run(String... args) {
        CommandLine cl = new CommandLine(new TeamBotsMain());
        cl.setOut(new PrintWriter(out, true));
        cl.setErr(new PrintWriter(err, true));
        return cl.execute(args);
    }

    @Test
    void aRefusedTeamExitsTwoBeforeKickOff() throws Exception {
        OldTeamClasses.write(dir, "NeedsOctant", true);
        assertThat(run("check", "--team-path", dir.toString(), "NeedsOctant")).isEqualTo(2);
        assertThat(err.toString()).contains("NeedsOctant refused before kick-off")
                .contains("method EDU.gatech.cc.is.util.Vec2.octant()I (used by NeedsOctant)");
        assertThat(out.toString()).isEmpty();
    }

    @Test
    void badValuesExitTwo() {
        assertThat(run("check", "--team-path", Teams.FOLDER.toString(), "--side", "north", Teams.FAST_BREAK))
                .isEqualTo(2);
        assertThat(run("check", "--team-path", Teams.FOLDER.toString(), "--seconds", "0", Teams.FAST_BREAK))
                .isEqualTo(2);
        assertThat(err.toString()).contains("--side must be west or east").contains("--seconds must be in");
        assertThat(run()).isEqualTo(2);
    }

    @Test
    void checkPlaysAndWritesTheConsoleToTheLog() throws Exception {
        OldTeamClasses.write(dir, "Chatty", false);
        Path log = dir.resolve("console.txt");
        assertThat(run("check", "--team-path", dir.toString(), "--seconds", "2", "--log", log.toString(), "Chatty"))
                .isZero();
        assertThat(Files.readAllLines(log)).hasSize(5).allMatch(l -> l.equals("west: kick-off"));
        assertThat(out.toString()).contains("teambots:Chatty (west)").contains("console lines: 5")
                .contains("x real time on one core");
    }

    @Test
    void theClasspathHoldsTheApi() throws Exception {
        assertThat(run("classpath")).isZero();
        Path cp = Path.of(out.toString().trim());
        assertThat(cp).exists();
        // a team compiled against it finds ControlSystemSS there
        try (java.net.URLClassLoader l = new java.net.URLClassLoader(new java.net.URL[] {cp.toUri().toURL()}, null)) {
            assertThat(l.getResource("EDU/gatech/cc/is/abstractrobot/ControlSystemSS.class")).isNotNull();
        }
    }
}
