package org.smas.match.launch;

import org.smas.auth.SecretSource;
import org.junit.jupiter.api.Test;
import org.smas.protocol.CoordinationMode;
import org.smas.protocol.Side;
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
        for (String m : List.of("sim", "ui", "coach", "rcs", "teambots")) {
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

        assertThat(sim).startsWith("/jdk/bin/java -XX:TieredStopAtLevel=1 -XX:+UseSerialGC -Xmn4m -XX:CompileThresholdScaling=0.1 -Dsmas.root=" + root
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
    void aTeamBotsSideIsHostedByTheSimulatorFromTheTeambotsJar(@TempDir Path root) throws Exception {
        MatchConfig cfg = MatchConfig.lockstep(42, 0.5, root.resolve("logs"))
                .with(b -> b.east(SideSetup.parse("teambots:smasteams.FastBreak", CoordinationMode.SYNCHRONIZED))
                        .teamPath("teams:extra.jar"));
        String sim = String.join(" ", new MatchCommands(fakeInstall(root), cfg, new MatchPorts(5000, 5001, 5002))
                .sim(Path.of("/s.json")));
        String here = Path.of("").toAbsolutePath().toString();
        assertThat(sim).contains(" -cp " + root + "/teambots/target/smas-teambots.jar org.smas.sim.SimMain ",
                "--west remote", "--east teambots:smasteams.FastBreak",
                "--team-path " + here + "/teams:" + here + "/extra.jar").doesNotContain(" -jar ");
        assertThat(sim).as("the teams' console output, to the file the in-process engine writes too")
                .contains("--team-console " + root.resolve("logs").resolve("teambots-console.log").toAbsolutePath());
        assertThat(String.join(" ", new MatchCommands(fakeInstall(root), MatchConfig.lockstep(42, 0.5, root),
                new MatchPorts(5000, 5001, 5002)).sim(Path.of("/s.json")))).doesNotContain("--team-console");
        MatchConfig shown = cfg.with(b -> b.headless(false));
        assertThat(String.join(" ", new MatchCommands(fakeInstall(root), shown, new MatchPorts(5000, 5001, 5002))
                .sim(Path.of("/s.json")))).as("the panel's jar hosts it too").contains("/ui/target/smas-ui.jar ");
    }

    @Test
    void twoCoachedTeamsEachHaveTheirOwnPortsAndSecret(@TempDir Path root) throws Exception {
        MatchConfig cfg = MatchConfig.lockstep(42, 0.5, root.resolve("logs"))
                .with(b -> b.east(SideSetup.parse("coached:--formation=design", CoordinationMode.SYNCHRONIZED)));
        MatchPorts west = new MatchPorts(5000, 5001, 5002);
        assertThat(west.eastTeam()).isEqualTo(new MatchPorts(5003, 5004, 5005));
        MatchCommands c = new MatchCommands(fakeInstall(root), cfg, west, Path.of("/w.key"), west.eastTeam(),
                Path.of("/e.key"));
        assertThat(cfg.coachedSides()).containsExactly(Side.WEST, Side.EAST);
        assertThat(String.join(" ", c.sim(Path.of("/s.json")))).contains("--west remote", "--east remote",
                "--vision-port 5001", "--action-port 5002", "--secret-file /w.key", "--east-vision-port 5004",
                "--east-action-port 5005", "--east-secret-file /e.key");
        assertThat(String.join(" ", c.coach(Side.WEST, Path.of("/c.json")))).contains("--port 5000",
                "--vision 127.0.0.1:5001", "--sim 127.0.0.1:5002", "--team west", "--secret-file /w.key")
                .doesNotContain("design");
        assertThat(String.join(" ", c.coach(Side.EAST, Path.of("/c.json")))).contains("--port 5003",
                "--vision 127.0.0.1:5004", "--sim 127.0.0.1:5005", "--team east", "--secret-file /e.key",
                "--formation=design");
        assertThat(String.join(" ", c.rcs(Side.WEST, 2))).contains("--coach 127.0.0.1:5000", "--name rcs-2 ",
                "--secret-file /w.key");
        assertThat(String.join(" ", c.rcs(Side.EAST, 2))).contains("--coach 127.0.0.1:5003", "--name rcs-2-east",
                "--secret-file /e.key");
        // a fresh secret: one of its own per team; a given one: shared
        Path dir = Files.createDirectories(root.resolve("keys"));
        Path westKey = SecretSource.fresh().resolve(dir);
        Path eastKey = SecretSource.fresh().resolveEast(dir, westKey);
        assertThat(eastKey.getFileName().toString()).isEqualTo(SecretSource.EAST_KEY_FILE);
        assertThat(Files.readString(eastKey)).isNotEqualTo(Files.readString(westKey));
        assertThat(SecretSource.file(westKey).resolveEast(dir, westKey)).isEqualTo(westKey);
        assertThat(SecretSource.none().resolveEast(dir, null)).isNull();
    }

    @Test
    void onlyAMatchWithItsPanelStartsTheUiJar(@TempDir Path root) throws Exception {
        MatchConfig shown = MatchConfig.lockstep(42, 0.5, root.resolve("logs")).with(b -> b.headless(false));
        String sim = String.join(" ", new MatchCommands(fakeInstall(root), shown, new MatchPorts(5000, 5001, 5002))
                .sim(Path.of("/s.json")));
        assertThat(sim).contains(" -jar " + root + "/ui/target/smas-ui.jar ").doesNotContain("--headless");
    }

    @Test
    void theSimulatorIsToldWhenToPlayUnauthenticatedSoItsPanelMakesNoSecretOfItsOwn(@TempDir Path root)
            throws Exception {
        MatchConfig shown = MatchConfig.lockstep(42, 0.5, root.resolve("logs")).with(b -> b.headless(false));
        MatchPorts ports = new MatchPorts(5000, 5001, 5002);
        assertThat(new MatchCommands(fakeInstall(root), shown, ports).simArgs(Path.of("/s.json")))
                .contains("--no-secret").doesNotContain("--secret-file");
        Path key = root.resolve("team.key");
        assertThat(new MatchCommands(fakeInstall(root), shown, ports, key).simArgs(Path.of("/s.json")))
                .containsSequence("--secret-file", key.toString()).doesNotContain("--no-secret");
        // a headless simulator makes no secret of its own: its command line stays open to one given by hand
        assertThat(new MatchCommands(fakeInstall(root), shown.with(b -> b.headless(true)), ports)
                .simArgs(Path.of("/s.json"))).doesNotContain("--no-secret", "--secret-file");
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
        assertThatThrownBy(() -> SideSetup.builtIn(TeamKind.DMOD).withCoachArgs(List.of("--supporters", "2")))
                .hasMessageContaining("coached team");
        assertThatThrownBy(() -> ok.withMinutes(0)).hasMessageContaining("minutes");
    }

    @Test
    void theLocalJvmDefaultsGiveWayToTheUsersOptionsOnTheSameSubject(@TempDir Path root) throws Exception {
        MatchConfig cfg = MatchConfig.lockstep(42, 0.5, root.resolve("logs")).with(
                b -> b.javaOpts(List.of("-XX:+UseG1GC")).rcsJavaOpts(List.of("-XX:TieredStopAtLevel=4", "-Xmn16m",
                        "-XX:CompileThresholdScaling=1")));
        MatchCommands c = new MatchCommands(fakeInstall(root), cfg, new MatchPorts(5000, 5001, 5002));
        assertThat(c.sim(Path.of("/s.json"))).contains("-XX:TieredStopAtLevel=1", "-XX:+UseG1GC", "-Xmn4m",
                        "-XX:CompileThresholdScaling=0.1")
                .doesNotContain("-XX:+UseSerialGC");
        assertThat(c.rcs(1)).contains("-XX:TieredStopAtLevel=4", "-XX:+UseG1GC", "-Xmn16m",
                        "-XX:CompileThresholdScaling=1")
                .doesNotContain("-XX:TieredStopAtLevel=1", "-XX:+UseSerialGC", "-Xmn4m",
                        "-XX:CompileThresholdScaling=0.1");
    }
}
