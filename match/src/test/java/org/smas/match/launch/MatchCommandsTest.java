package org.smas.match.launch;

import org.junit.jupiter.api.Test;
import org.smas.protocol.CoordinationMode;
import org.smas.sim.ClockMode;
import org.smas.sim.play.TeamKind;
import org.junit.jupiter.api.io.TempDir;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

class MatchCommandsTest {

    private static Installation fakeInstall(Path root) throws Exception {
        for (String m : List.of("sim", "ui", "coach", "rcs")) {
            Path jar = root.resolve(m).resolve("target").resolve("smas-" + m + ".jar");
            Files.createDirectories(jar.getParent());
            Files.writeString(jar, "");
        }
        return new Installation(root, Path.of("/jdk/bin/java"));
    }

    @Test
    void everyProcessGetsTheSamePortsAndSettings(@TempDir Path root) throws Exception {
        MatchConfig cfg = MatchConfig.lockstep(42, 0.5, root.resolve("logs"));
        MatchCommands c = new MatchCommands(fakeInstall(root), cfg, new MatchPorts(5000, 5001, 5002));

        String sim = String.join(" ", c.sim(Path.of("/s.json")));
        String coach = String.join(" ", c.coach(Path.of("/c.json")));
        String rcs = String.join(" ", c.rcs(3));

        assertThat(sim).startsWith("/jdk/bin/java -XX:TieredStopAtLevel=1 -XX:+UseSerialGC -Dsmas.root=" + root
                        + " -jar " + root + "/sim/target/smas-sim.jar")
                .contains("--headless", "--seed 42", "--minutes 0.5", "--clock lockstep", "--west remote",
                        "--east dmod", "--vision-port 5001", "--action-port 5002", "--summary /s.json");
        assertThat(coach).contains("--port 5000", "--vision 127.0.0.1:5001", "--sim 127.0.0.1:5002",
                "--team west", "--mode synchronized", "--report /c.json");
        assertThat(rcs).contains("--coach 127.0.0.1:5000", "--name rcs-3");
    }

    @Test
    void aCoachedEastTeamGetsItsCoachOnTheEast(@TempDir Path root) throws Exception {
        MatchConfig cfg = MatchConfig.lockstep(42, 0.5, root.resolve("logs"))
                .with(b -> b.west(SideSetup.of(TeamKind.DMOD))
                        .east(SideSetup.parse("coached:--pass-policy=design", CoordinationMode.SEQUENTIAL)));
        MatchCommands c = new MatchCommands(fakeInstall(root), cfg, new MatchPorts(5000, 5001, 5002));
        assertThat(String.join(" ", c.sim(Path.of("/s.json")))).contains("--west dmod", "--east remote");
        assertThat(c.coachArgs()).containsSequence("--team", "east").containsSequence("--mode", "sequential")
                .contains("--pass-policy=design");
        assertThat(cfg.coachedSide()).isEqualTo(org.smas.protocol.Side.EAST);
    }

    @Test
    void onlyAMatchWithItsPanelStartsTheUiJar(@TempDir Path root) throws Exception {
        MatchConfig shown = MatchConfig.lockstep(42, 0.5, root.resolve("logs")).with(b -> b.headless(false));
        String sim = String.join(" ", new MatchCommands(fakeInstall(root), shown, new MatchPorts(5000, 5001, 5002))
                .sim(Path.of("/s.json")));
        assertThat(sim).contains(" -jar " + root + "/ui/target/smas-ui.jar ").doesNotContain("--headless");
    }

    @Test
    void faultsAreInjectedOnceOnEveryStream(@TempDir Path root) throws Exception {
        MatchConfig plain = MatchConfig.lockstep(42, 0.5, root.resolve("logs"));
        MatchConfig cfg = plain.withFaults("loss=0.2,delay=5ms", 7).withMinutes(1);
        MatchCommands c = new MatchCommands(fakeInstall(root), cfg, new MatchPorts(5000, 5001, 5002));

        // frames out and actions in at the simulator, instructions out at the coach
        for (List<String> cmd : List.of(c.sim(Path.of("/s.json")), c.coach(Path.of("/c.json")))) {
            assertThat(cmd).containsSequence("--faults", "loss=0.2,delay=5ms", "--faults-seed", "7");
        }
        // the simulator already loses actions on receipt: the robots must not lose them a second time
        assertThat(c.rcs(1)).doesNotContain("--faults");
        assertThat(new MatchCommands(fakeInstall(root), plain, new MatchPorts(5000, 5001, 5002)).sim(Path.of("/s")))
                .doesNotContain("--faults");
    }

    @Test
    void wholeMinutesPrintWithoutAFraction() {
        assertThat(MatchCommands.minutes(5)).isEqualTo("5");
        assertThat(MatchCommands.minutes(0.25)).isEqualTo("0.25");
    }

    @Test
    void aMissingJarIsAClearError(@TempDir Path root) {
        Installation none = new Installation(root, Path.of("java"));
        assertThatThrownBy(() -> none.jar("sim")).hasMessageContaining("smas-sim.jar").hasMessageContaining("build");
    }

    @Test
    void badSettingsAreRejected(@TempDir Path dir) {
        MatchConfig ok = MatchConfig.lockstep(1, 1, dir);
        assertThatThrownBy(() -> ClockMode.parse("fast")).hasMessageContaining("clock");
        assertThatThrownBy(() -> CoordinationMode.parse("chaotic")).hasMessageContaining("mode");
        assertThatThrownBy(() -> TeamKind.parse("martians")).hasMessageContaining("team");
        assertThatThrownBy(() -> ok.with(b -> b.east(SideSetup.of(TeamKind.REMOTE))))
                .hasMessageContaining("two coached teams");
        assertThatThrownBy(() -> SideSetup.builtIn(TeamKind.DMOD).withCoachArgs(List.of("--supporters", "2")))
                .hasMessageContaining("coached team");
        assertThatThrownBy(() -> ok.withMinutes(0)).hasMessageContaining("minutes");
    }

    @Test
    void theLocalJvmDefaultsGiveWayToTheUsersOptionsOnTheSameSubject(@TempDir Path root) throws Exception {
        MatchConfig cfg = MatchConfig.lockstep(42, 0.5, root.resolve("logs")).with(
                b -> b.javaOpts(List.of("-XX:+UseG1GC")).rcsJavaOpts(List.of("-XX:TieredStopAtLevel=4")));
        MatchCommands c = new MatchCommands(fakeInstall(root), cfg, new MatchPorts(5000, 5001, 5002));
        assertThat(c.sim(Path.of("/s.json"))).contains("-XX:TieredStopAtLevel=1", "-XX:+UseG1GC")
                .doesNotContain("-XX:+UseSerialGC");
        assertThat(c.rcs(1)).contains("-XX:TieredStopAtLevel=4", "-XX:+UseG1GC")
                .doesNotContain("-XX:TieredStopAtLevel=1", "-XX:+UseSerialGC");
    }
}
