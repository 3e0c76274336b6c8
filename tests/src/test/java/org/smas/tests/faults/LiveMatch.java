package org.smas.tests.faults;

import org.smas.match.launch.SideSetup;
import org.smas.sim.ClockMode;
import org.smas.sim.play.TeamKind;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.time.Instant;
import java.time.OffsetDateTime;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.smas.match.launch.ChildProcess;
import org.smas.match.launch.Installation;
import org.smas.match.launch.MatchCommands;
import org.smas.match.launch.MatchConfig;
import org.smas.match.launch.MatchPorts;
import org.smas.match.launch.Ports;
import org.smas.match.launch.ProcessSupervisor;

import static org.awaitility.Awaitility.await;

/**
 * A real-time match whose processes a fault test starts, kills and restarts one by one (the launcher's
 * command lines and process supervision, without its fixed start-up order). Every log line carries a
 * wall-clock time stamp, so the test can measure how long a recovery took.
 */
final class LiveMatch implements AutoCloseable {
    static final Duration WAIT = Duration.ofSeconds(60);
    private static final Pattern STAMP = Pattern.compile("^(\\d{4}-\\d\\d-\\d\\dT\\d\\d:\\d\\d:\\d\\d\\.\\d{3}(?:Z|[+-]\\d\\d:\\d\\d)) ");
    /** slf4j-simple time stamps with a zone, so that lines of several processes compare. */
    static final List<String> STAMPED_LOGS = List.of("-Dorg.slf4j.simpleLogger.showDateTime=true",
            "-Dorg.slf4j.simpleLogger.dateTimeFormat=yyyy-MM-dd'T'HH:mm:ss.SSSXXX");

    final Path dir;
    final MatchConfig config;
    final MatchPorts ports;
    final MatchCommands commands;
    final ProcessSupervisor supervisor;
    private final List<String> simExtra;
    private final List<String> coachExtra;
    private final List<String> rcsExtra;
    ChildProcess sim;

    LiveMatch(Installation install, Path dir, String west, double minutes, List<String> simExtra,
              List<String> coachExtra, List<String> rcsExtra) throws IOException {
        this.dir = dir;
        this.config = new MatchConfig.Builder().noTimeout().build().with(b -> b.seed(5)
                .minutes(minutes)
                .clock(ClockMode.REALTIME)
                .west(SideSetup.of(TeamKind.parse(west)))
                .record(dir.resolve("match.log"))
                .logDir(dir)
                .javaOpts(STAMPED_LOGS)
                .lockstepTimeoutMs(null)
                .failsafeMs(null)
                .answerTimeoutMs(null));
        this.ports = MatchPorts.from(0);
        this.commands = new MatchCommands(install, config, ports);
        this.supervisor = new ProcessSupervisor(dir, null, Duration.ofSeconds(5));
        this.simExtra = simExtra;
        this.coachExtra = coachExtra;
        this.rcsExtra = rcsExtra;
        Files.createDirectories(dir);
    }

    Path simSummary() {
        return dir.resolve("sim-summary.json");
    }

    ChildProcess startSim() throws IOException {
        List<String> cmd = new ArrayList<>(commands.sim(simSummary()));
        cmd.addAll(simExtra);
        sim = supervisor.start("sim", cmd, dir.resolve("sim.log"));
        await().atMost(WAIT).until(() -> Ports.udpBound(ports.vision()) && Ports.udpBound(ports.action()));
        return sim;
    }

    ChildProcess startCoach(String name) throws IOException {
        List<String> cmd = new ArrayList<>(commands.coach(dir.resolve(name + "-report.json")));
        cmd.addAll(coachExtra);
        ChildProcess c = supervisor.start(name, cmd, dir.resolve(name + ".log"));
        await().atMost(WAIT).until(() -> Ports.tcpListening(ports.coach()) || !c.isAlive());
        return c;
    }

    ChildProcess startRcs(int number, String name) throws IOException {
        List<String> cmd = new ArrayList<>(commands.rcs(number));
        cmd.addAll(rcsExtra);
        return supervisor.start(name, cmd, dir.resolve(name + ".log"));
    }

    /** SIGKILL: no shutdown hook runs, no statistics, sockets closed by the kernel. */
    static void killHard(ChildProcess p) {
        ProcessHandle.of(p.pid()).ifPresent(ProcessHandle::destroyForcibly);
    }

    static String log(ChildProcess p) {
        try {
            // byte for byte: a log may hold non-UTF-8 excerpts of garbage, or a half-written last character
            return new String(Files.readAllBytes(p.log()), java.nio.charset.StandardCharsets.ISO_8859_1);
        } catch (IOException e) {
            return "";
        }
    }

    /** The robot id an RCS got its permit for, from its log. */
    static Optional<Integer> robotOf(ChildProcess rcs) {
        Matcher m = Pattern.compile("permit for robot (\\d+)").matcher(log(rcs));
        return m.find() ? Optional.of(Integer.parseInt(m.group(1))) : Optional.empty();
    }

    /** Time stamps of the log lines containing {@code text}, in order. */
    static List<Instant> stamps(ChildProcess p, String text) {
        List<Instant> out = new ArrayList<>();
        for (String line : log(p).split("\n")) {
            if (line.contains(text)) {
                Matcher m = STAMP.matcher(line);
                if (m.find()) {
                    out.add(OffsetDateTime.parse(m.group(1)).toInstant());
                }
            }
        }
        return out;
    }

    @Override
    public void close() throws InterruptedException {
        supervisor.close();
    }
}
