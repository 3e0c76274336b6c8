package org.smas.tests.system;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.function.BooleanSupplier;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestInfo;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.extension.ExtendWith;
import org.smas.match.MatchEngineKind;
import org.smas.match.launch.ChildProcess;
import org.smas.match.launch.MatchConfig;
import org.smas.match.launch.Ports;
import org.smas.match.launch.ProcessSupervisor;
import org.smas.match.launch.SideSetup;
import org.smas.protocol.CoordinationMode;

/**
 * A TeamBots team played distributed: the simulator, a coach handing out the permits ({@code --team east}) and
 * five RCS JVMs each playing one robot with {@code smas rcs --brain teambots:CLASS}, on loopback, under a team
 * secret. Every robot of a team without shared state and without randomness (ManMarking) decides on the same
 * frames as when the simulator hosts the whole team, so the record is the hosted one, byte for byte, once the
 * coach's instruction copies (which the TeamBots robots ignore) are left out.
 */
@Tag("system")
@Timeout(value = 4, unit = TimeUnit.MINUTES)
@ExtendWith(KeepLogsOnFailure.class)
class TeamBotsRcsSystemTest {
    static final double MINUTES = 0.25;
    static final String TEAM = "teambots:smasteams.ManMarking";
    /** Our own API teams, compiled by the teambots module. */
    static final Path TEAMS = SystemMatches.INSTALL.root().resolve("teambots").resolve("target").resolve("teams");
    private static final Duration READY = Duration.ofSeconds(45);

    @Test
    void fiveTeamBotsRcsProcessesPlayTheHostedMatch(TestInfo info) throws Exception {
        Path dir = SystemLogs.fresh(info);
        long seed = 5;
        int coach = Ports.freeTcpPort();
        int vision = Ports.freeUdpPort();
        int action = Ports.freeUdpPort();
        Path key = dir.resolve("team.key");
        Files.writeString(key, "a-secret-for-this-test-" + System.nanoTime() + "\n");
        Path record = dir.resolve("distributed.log");
        List<String> secret = List.of("--secret-file", key.toString());
        try (ProcessSupervisor sup = new ProcessSupervisor(dir, null, Duration.ofSeconds(5))) {
            List<String> sim = java("teambots", "org.smas.sim.SimMain", "--headless", "--clock", "lockstep",
                    "--minutes", Double.toString(MINUTES), "--seed", Long.toString(seed), "--west", "dmod", "--east",
                    "remote", "--bind", "127.0.0.1", "--vision-port", Integer.toString(vision), "--action-port",
                    Integer.toString(action), "--lockstep-timeout-ms", "20000", "--failsafe-ms", "60000",
                    "--record", record.toString());
            sim.addAll(secret);
            ChildProcess simulator = sup.start("sim", sim, dir.resolve("sim.log"));
            await(sup, () -> Ports.udpBound(vision) && Ports.udpBound(action));
            List<String> coachCmd = java("coach", "org.smas.coach.CoachMain", "--port", Integer.toString(coach),
                    "--bind", "127.0.0.1", "--vision", "127.0.0.1:" + vision, "--sim", "127.0.0.1:" + action,
                    "--team", "east");
            coachCmd.addAll(secret);
            ChildProcess theCoach = sup.start("coach", coachCmd, dir.resolve("coach.log"));
            await(sup, () -> Ports.tcpListening(coach));
            List<ChildProcess> robots = new ArrayList<>();
            for (int i = 1; i <= MatchConfig.ROBOTS; i++) {
                List<String> rcs = java("teambots", "org.smas.rcs.RcsMain", "--coach", "127.0.0.1:" + coach,
                        "--bind", "127.0.0.1", "--name", "rcs-" + i, "--answer-timeout-ms", "20000", "--brain", TEAM,
                        "--team-path", TEAMS.toString(), "--seed", Long.toString(seed));
                rcs.addAll(secret);
                robots.add(sup.start("rcs-" + i, rcs, dir.resolve("rcs-" + i + ".log")));
            }
            assertThat(simulator.awaitExit(Duration.ofMinutes(3))).as("the match ends").isTrue();
            assertThat(simulator.exitCode()).isZero();
            for (ChildProcess r : robots) {
                assertThat(r.awaitExit(Duration.ofSeconds(20))).as("%s exits after the final whistle", r).isTrue();
                assertThat(r.exitCode()).as(r.name()).isZero();
                assertThat(Files.readString(r.log())).contains("permit for robot");
            }
            sup.stop(List.of(theCoach));
        }

        Path hosted = dir.resolve("hosted.log");
        MatchEngineKind.INPROC.runner().play(MatchConfig.lockstep(seed, MINUTES, dir.resolve("inproc"))
                .with(b -> b.west(SideSetup.parse("dmod", CoordinationMode.SYNCHRONIZED))
                        .east(SideSetup.parse(TEAM, CoordinationMode.SYNCHRONIZED)).teamPath(TEAMS.toString())
                        .record(hosted)));

        String distributed = Files.readString(record, StandardCharsets.US_ASCII);
        long copies = distributed.lines().filter(l -> l.startsWith("CH 2;")).count();
        assertThat(copies).as("the permit-giving coach's instruction copies are on the record").isPositive();
        assertThat(distributed.lines().filter(l -> l.startsWith("DS "))).as("the labels the RCSs sent (DS pieces)")
                .isNotEmpty();
        byte[] withoutCopies = (String.join("\n", distributed.lines().filter(l -> !l.startsWith("CH 2;")).toList())
                + "\n").getBytes(StandardCharsets.US_ASCII);
        // the simulator that hosts the team names it in the header; to one that relays it the side is only remote
        String hostedText = Files.readString(hosted, StandardCharsets.US_ASCII);
        String teamLine = "# east_team=" + TEAM;
        assertThat(hostedText.lines()).contains(teamLine);
        assertThat(distributed.lines()).doesNotContain(teamLine);
        byte[] inproc = (String.join("\n", hostedText.lines().filter(l -> !l.equals(teamLine)).toList()) + "\n")
                .getBytes(StandardCharsets.US_ASCII);
        assertThat(inproc.length).as("the log has every tick").isGreaterThan(1000);
        assertThat(EnginesAgreeSystemTest.mismatchLine(withoutCopies, inproc))
                .as("first differing line of %s (without CH 2 lines) and %s", record, hosted).isEqualTo(-1);
    }

    private static List<String> java(String module, String mainClass, String... args) {
        List<String> cmd = new ArrayList<>(List.of(SystemMatches.INSTALL.java().toString(),
                "-Dsmas.root=" + SystemMatches.INSTALL.root(), "-cp", SystemMatches.INSTALL.jar(module).toString(),
                mainClass));
        cmd.addAll(List.of(args));
        return cmd;
    }

    private static void await(ProcessSupervisor sup, BooleanSupplier ready) throws InterruptedException {
        long end = System.nanoTime() + READY.toNanos();
        while (!ready.getAsBoolean()) {
            ChildProcess ended = sup.nextExit(Duration.ofMillis(20));
            assertThat(ended).as("a process ended before the match was set up").isNull();
            assertThat(System.nanoTime()).as("ready within %s", READY).isLessThan(end);
        }
    }
}
