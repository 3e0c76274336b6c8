package org.smas.tests.lan;

import static org.assertj.core.api.Assertions.assertThat;
import static org.awaitility.Awaitility.await;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.time.Instant;
import java.time.OffsetDateTime;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Collectors;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestInfo;
import org.junit.jupiter.api.Timeout;
import org.smas.match.launch.ChildProcess;
import org.smas.match.launch.Installation;
import org.smas.match.launch.MatchCommands;
import org.smas.match.launch.MatchConfig;
import org.smas.match.launch.MatchPorts;
import org.smas.match.launch.ProcessSupervisor;
import org.smas.match.logs.LogScanner;
import org.smas.match.regression.MatchLogDigest;

/**
 * A real LAN made of network namespaces ({@link NetNamespaces}): the simulator and the coach on host A
 * (10.203.0.1), each RCS on a host of its own (10.203.0.11–15), a stranger on 10.203.0.66, all joined by a bridge.
 * <ul>
 *   <li>a lockstep match across the hosts, without and with the team secret, plays exactly the stored loopback
 *       regression match of the same seed (same match-log SHA-256);</li>
 *   <li>a real-time match with the secret and multicast vision on a named interface, with an eavesdropper on the
 *       path of the actions and of one robot's permit exchange, then attacks from the stranger's host and from a
 *       robot's own host — every forged, unsigned, replayed and re-addressed action, forged frame and wrong or
 *       replayed permit answer is refused and counted, none taken — and a {@code kill -9} of an RCS whose restart
 *       on its host gets its permit and its robot back.</li>
 * </ul>
 * Skipped, with the reason, where network namespaces cannot be made (not root, no iproute2).
 */
@Tag("system")
@org.junit.jupiter.api.extension.ExtendWith(DeleteLogsWhenPassed.class)
class LanSystemTest {
    private static final String SECRET = "lan-team-secret-2026";
    private static final Installation INSTALL = Installation.locate();
    private static final MatchPorts PORTS = new MatchPorts(40000, 40001, 40002);
    private static final String GROUP = "239.203.0.1:40100";
    private static final Duration WAIT = Duration.ofSeconds(90);
    private static final Pattern STAMP = Pattern.compile(
            "^(\\d{4}-\\d\\d-\\d\\dT\\d\\d:\\d\\d:\\d\\d\\.\\d{3}(?:Z|[+-]\\d\\d:\\d\\d)) ");
    private static final List<String> STAMPED_LOGS = List.of("-Dorg.slf4j.simpleLogger.showDateTime=true",
            "-Dorg.slf4j.simpleLogger.dateTimeFormat=yyyy-MM-dd'T'HH:mm:ss.SSSXXX");

    @BeforeAll
    static void namespacesCanBeMade() {
        String why = NetNamespaces.unavailable();
        Assumptions.assumeTrue(why == null, "LAN system test skipped: " + why);
    }

    private static Map<String, Integer> hosts() {
        Map<String, Integer> h = new LinkedHashMap<>();
        h.put("a", 1);
        for (int i = 1; i <= 5; i++) {
            h.put("r" + i, 10 + i);
        }
        h.put("x", 66);
        return h;
    }

    /** {@code tests/target/system-logs/LanSystemTest/<test>/}: every process's log, kept when the test fails. */
    static Path logDir(String method) {
        String p = System.getProperty("smas.logs");
        Path base = (p != null && !p.isBlank() ? Path.of(p) : Path.of("target", "system-logs")).toAbsolutePath();
        return base.resolve("LanSystemTest").resolve(method);
    }

    static Path fresh(TestInfo info) throws IOException {
        Path dir = logDir(info.getTestMethod().orElseThrow().getName());
        if (Files.exists(dir)) {
            try (var s = Files.walk(dir)) {
                for (Path f : s.sorted(java.util.Comparator.reverseOrder()).toList()) {
                    Files.delete(f);
                }
            }
        }
        Files.createDirectories(dir);
        return dir;
    }

    static void figure(String what, Object value) {
        System.out.println("FIGURE " + what + ": " + value);
    }

    /** The command with {@code flag}'s value replaced (or the flag added). */
    private static List<String> with(List<String> cmd, String flag, String value) {
        List<String> out = new ArrayList<>(cmd);
        int i = out.indexOf(flag);
        if (i >= 0) {
            out.set(i + 1, value);
        } else {
            out.add(flag);
            out.add(value);
        }
        return out;
    }

    /** One match's processes, each in its host's namespace. */
    private static final class LanMatch implements AutoCloseable {
        final NetNamespaces lan;
        final Path dir;
        final MatchCommands commands;
        final ProcessSupervisor supervisor;
        final List<String> secretArgs;

        LanMatch(NetNamespaces lan, Path dir, MatchConfig config, boolean secret) throws IOException {
            this.lan = lan;
            this.dir = dir;
            this.commands = new MatchCommands(INSTALL, config, PORTS);
            this.supervisor = new ProcessSupervisor(dir, null, Duration.ofSeconds(5));
            Path key = dir.resolve("team.key");
            Files.writeString(key, SECRET + "\n");
            this.secretArgs = secret ? List.of("--secret-file", key.toString()) : List.of();
        }

        String a() {
            return lan.address("a");
        }

        ChildProcess start(String host, String name, List<String> cmd) throws IOException {
            return supervisor.start(name, lan.exec(host, cmd), dir.resolve(name + ".log"));
        }

        ChildProcess sim(List<String> extra) throws IOException {
            return sim("sim", dir.resolve("sim-summary.json"), extra);
        }

        ChildProcess sim(String name, Path summary, List<String> extra) throws IOException {
            List<String> cmd = with(commands.sim(summary), "--bind", "0.0.0.0");
            cmd.addAll(secretArgs);
            cmd.addAll(extra);
            ChildProcess p = start("a", name, cmd);
            awaitLog(p, "match: ");
            return p;
        }

        /** A {@link LanTool} (or {@link RestartAttacks}) run on {@code host}. */
        ChildProcess tool(String host, String name, String... args) throws IOException {
            List<String> cmd = new ArrayList<>(List.of(INSTALL.java().toString(), "-cp",
                    System.getProperty("java.class.path"), LanTool.class.getName()));
            cmd.addAll(List.of(args));
            return start(host, name, cmd);
        }

        ChildProcess coach(String simEndpoint) throws IOException {
            List<String> cmd = with(with(commands.coach(dir.resolve("coach-report.json")), "--bind", "0.0.0.0"), "--advertise-host", a());
            cmd = with(cmd, "--sim", simEndpoint);
            cmd.addAll(secretArgs);
            ChildProcess p = start("a", "coach", cmd);
            awaitLog(p, "listening on");
            return p;
        }

        ChildProcess rcs(int i, String name, String coachEndpoint, List<String> extra) throws IOException {
            List<String> cmd = with(with(commands.rcs(i), "--coach", coachEndpoint), "--bind", lan.address("r" + i));
            cmd = with(cmd, "--name", name);
            cmd.addAll(secretArgs);
            cmd.addAll(extra);
            return start("r" + i, name, cmd);
        }

        @Override
        public void close() throws InterruptedException {
            supervisor.close();
        }
    }

    static String log(ChildProcess p) {
        try {
            return new String(Files.readAllBytes(p.log()), StandardCharsets.ISO_8859_1);
        } catch (IOException e) {
            return "";
        }
    }

    static void awaitLog(ChildProcess p, String text) {
        await().atMost(WAIT).until(() -> log(p).contains(text) || !p.isAlive());
        assertThat(log(p)).as("%s (exit %s)", p.name(), p.isAlive() ? "-" : p.exitCode()).contains(text);
    }

    static List<Instant> stamps(ChildProcess p, String text) {
        List<Instant> out = new ArrayList<>();
        for (String line : log(p).split("\n")) {
            Matcher m = STAMP.matcher(line);
            if (line.contains(text) && m.find()) {
                out.add(OffsetDateTime.parse(m.group(1)).toInstant());
            }
        }
        return out;
    }

    static JsonNode json(Path file) throws IOException {
        return new ObjectMapper().readTree(file.toFile());
    }

    static JsonNode stored(long seed) throws IOException {
        try (InputStream in = LanSystemTest.class.getResourceAsStream("/regression/seed-" + seed + ".json")) {
            return new ObjectMapper().readTree(in);
        }
    }

    static void assertCleanLogs(List<ChildProcess> processes, List<Pattern> allowed) throws IOException {
        List<Path> logs = processes.stream().map(ChildProcess::log).toList();
        List<LogScanner.Finding> found = new LogScanner(allowed).scanAll(logs);
        assertThat(found).as("unexpected WARN/ERROR lines:%n%s",
                found.stream().map(Object::toString).collect(Collectors.joining("\n"))).isEmpty();
    }

    /** Plays the lockstep regression match of {@code seed} across the namespaces; returns the sim summary. */
    private static JsonNode lockstep(NetNamespaces lan, Path dir, long seed, boolean secret) throws Exception {
        Files.createDirectories(dir);
        MatchConfig config = MatchConfig.lockstep(seed, 0.5, dir).withRecord(dir.resolve("match.log"));
        try (LanMatch m = new LanMatch(lan, dir, config, secret)) {
            ChildProcess sim = m.sim(List.of());
            ChildProcess coach = m.coach("127.0.0.1:" + PORTS.action());
            List<ChildProcess> rcs = new ArrayList<>();
            for (int i = 1; i <= 5; i++) {
                rcs.add(m.rcs(i, "rcs-" + i, m.a() + ":" + PORTS.coach(), List.of()));
            }
            assertThat(sim.awaitExit(Duration.ofSeconds(150))).as("the lockstep match ends").isTrue();
            assertThat(sim.exitCode()).as(log(sim)).isZero();
            for (ChildProcess r : rcs) {
                assertThat(r.awaitExit(Duration.ofSeconds(30))).as(r.name() + " exits").isTrue();
                assertThat(r.exitCode()).as(log(r)).isZero();
            }
            m.supervisor.stop(List.of(coach));
            List<ChildProcess> all = new ArrayList<>(rcs);
            all.add(sim);
            all.add(coach);
            assertCleanLogs(all, List.of());
            assertThat(log(sim)).contains(secret ? "must be signed under the team secret" : "unauthenticated");
            for (ChildProcess r : rcs) {
                assertThat(log(r)).containsPattern("permit for robot \\d+ .*simulator /?" + Pattern.quote(m.a()));
            }
            return json(dir.resolve("sim-summary.json"));
        }
    }

    @Test
    @Timeout(480)
    void aLockstepMatchAcrossHostsIsTheLoopbackMatchWithAndWithoutTheSecret(TestInfo info) throws Exception {
        Path dir = fresh(info);
        JsonNode expected = stored(1);
        try (NetNamespaces lan = NetNamespaces.create(hosts())) {
            for (boolean secret : new boolean[] {false, true}) {
                Path d = dir.resolve(secret ? "with-secret" : "without-secret");
                JsonNode s = lockstep(lan, d, 1, secret);
                String sha = MatchLogDigest.sha256(d.resolve("match.log"));
                assertThat(sha).as("match log of the LAN match (secret %s) = the stored loopback match", secret)
                        .isEqualTo(expected.path("log_sha256").asText());
                assertThat(s.path("ticks").asLong()).isEqualTo(expected.path("ticks").asLong());
                assertThat(s.path("actions_applied").asLong()).isEqualTo(expected.path("actions_applied").asLong());
                if (secret) {
                    JsonNode auth = s.path("control").path("authenticated");
                    assertThat(auth.path("new_permit").asLong()).isEqualTo(5);
                    assertThat(auth.path("unsigned").asLong() + auth.path("bad_mac").asLong()
                            + auth.path("replayed").asLong() + auth.path("old_permit").asLong()).isZero();
                } else {
                    assertThat(s.path("control").has("authenticated")).isFalse();
                }
                figure("LAN lockstep seed 1 " + (secret ? "with" : "without") + " secret",
                        "log sha " + sha.substring(0, 12) + ", " + s.path("ticks") + " ticks, "
                                + String.format(java.util.Locale.ROOT, "%.0f", s.path("ticks_per_second").asDouble())
                                + " ticks/s, wall " + s.path("wall_seconds") + " s");
            }
        }
    }

    @Test
    @Timeout(480)
    void realTimeResponseAcrossHostsWithAndWithoutTheSecret(TestInfo info) throws Exception {
        Path dir = fresh(info);
        try (NetNamespaces lan = NetNamespaces.create(hosts())) {
            for (boolean secret : new boolean[] {false, true}) {
                Path d = dir.resolve(secret ? "with-secret" : "without-secret");
                Files.createDirectories(d);
                MatchConfig config = realtime(1, 0.5, d, null, List.of());
                try (LanMatch m = new LanMatch(lan, d, config, secret)) {
                    // headless: the match starts once the five robots have subscribed and answered a second of frames
                    ChildProcess sim = m.sim(List.of());
                    ChildProcess coach = m.coach("127.0.0.1:" + PORTS.action());
                    List<ChildProcess> rcs = new ArrayList<>();
                    for (int i = 1; i <= 5; i++) {
                        rcs.add(m.rcs(i, "rcs-" + i, m.a() + ":" + PORTS.coach(), List.of()));
                    }
                    assertThat(sim.awaitExit(Duration.ofSeconds(150))).as("the match ends").isTrue();
                    assertThat(sim.exitCode()).isZero();
                    for (ChildProcess r : rcs) {
                        assertThat(r.awaitExit(Duration.ofSeconds(30))).as(r.name() + " exits").isTrue();
                    }
                    m.supervisor.stop(List.of(coach));
                    List<ChildProcess> all = new ArrayList<>(rcs);
                    all.add(sim);
                    all.add(coach);
                    assertCleanLogs(all, List.of());
                    JsonNode s = json(d.resolve("sim-summary.json"));
                    assertThat(s.path("complete").asBoolean()).isTrue();
                    JsonNode r = s.path("response_ms");
                    assertThat(r.path("count").asLong()).isPositive();
                    figure("LAN real-time 0.5 min " + (secret ? "with" : "without") + " secret, response ms",
                            "p50 " + r.path("p50") + ", p99 " + r.path("p99") + ", mean " + r.path("mean")
                                    + "; network ms p50 " + s.path("network_ms").path("p50") + "; actions applied "
                                    + s.path("actions_applied") + ", late or missing "
                                    + s.path("late_or_missing_actions"));
                }
            }
        }
    }

    @Test
    @Timeout(480)
    void withTheSecretOnlyPermitHoldersMoveRobotsAndARestartedRobotComesBack(TestInfo info) throws Exception {
        Path dir = fresh(info);
        // long enough for a loaded machine; the test ends it (SIGTERM) once everything is checked
        MatchConfig config = realtime(1, 5.0, dir, dir.resolve("match.log"), STAMPED_LOGS);
        try (NetNamespaces lan = NetNamespaces.create(hosts()); LanMatch m = new LanMatch(lan, dir, config, true)) {
            String a = m.a();
            String cp = System.getProperty("java.class.path");
            String javaBin = INSTALL.java().toString();
            Path udpCapture = dir.resolve("actions.capture");
            Path tcpCapture = dir.resolve("permits.capture");
            // the match starts by itself at once: with multicast vision the robots do not subscribe
            ChildProcess sim = m.sim(List.of("--multicast", GROUP, "--interface", NetNamespaces.NIC,
                    "--start-when", "0"));
            // an eavesdropper on host A sees every action and robot 1's permit exchange, forwarding them
            ChildProcess udpRelay = m.start("a", "relay-udp", List.of(javaBin, "-cp", cp, LanTool.class.getName(),
                    "relay-udp", "40102", "127.0.0.1:" + PORTS.action(), udpCapture.toString()));
            ChildProcess tcpRelay = m.start("a", "relay-tcp", List.of(javaBin, "-cp", cp, LanTool.class.getName(),
                    "relay-tcp", "40010", "127.0.0.1:" + PORTS.coach(), tcpCapture.toString()));
            awaitLog(udpRelay, "relaying UDP");
            awaitLog(tcpRelay, "relaying TCP");
            ChildProcess coach = m.coach("127.0.0.1:40102");
            List<String> multicast = List.of("--vision-multicast", GROUP, "--interface", NetNamespaces.NIC);
            List<ChildProcess> rcs = new ArrayList<>();
            for (int i = 1; i <= 5; i++) {
                String coachAt = i == 1 ? a + ":40010" : a + ":" + PORTS.coach();
                rcs.add(m.rcs(i, "rcs-" + i, coachAt, multicast));
            }
            for (ChildProcess r : rcs) {
                awaitLog(r, "vision frames arriving from /" + a + ":" + PORTS.vision());
            }
            await().atMost(WAIT).until(() -> Files.exists(udpCapture) && Files.readAllLines(udpCapture).size() > 400);

            // attacks from the stranger's host and from robot 2's own host
            String frameTargets = java.util.stream.IntStream.rangeClosed(1, 5)
                    .mapToObj(i -> lan.address("r" + i) + ":40100").collect(Collectors.joining(","));
            long[] sent = new long[5];
            long[] permits = new long[3];
            for (String host : List.of("x", "r2")) {
                ChildProcess attack = m.start(host, "attack-" + host, List.of(javaBin, "-cp", cp,
                        LanTool.class.getName(), "attack", a + ":" + PORTS.action(), a + ":" + PORTS.coach(),
                        udpCapture.toString(), tcpCapture.toString(), frameTargets));
                assertThat(attack.awaitExit(Duration.ofSeconds(120))).isTrue();
                String out = log(attack);
                assertThat(attack.exitCode()).as(out).isZero();
                Matcher s = Pattern.compile("SENT unsigned=(\\d+) forged=(\\d+) replayed=(\\d+) other_key=(\\d+) "
                        + "frames=(\\d+)").matcher(out);
                Matcher p = Pattern.compile("PERMITS wrong=(\\d+) replayed=(\\d+) declined=(\\d+) granted=(\\d+)")
                        .matcher(out);
                assertThat(s.find() && p.find()).as(out).isTrue();
                for (int k = 0; k < 5; k++) {
                    sent[k] += Long.parseLong(s.group(k + 1));
                }
                for (int k = 0; k < 3; k++) {
                    permits[k] += Long.parseLong(p.group(k + 1 == 3 ? 4 : k + 1));
                }
                assertThat(Long.parseLong(p.group(3))).as("declined").isEqualTo(20);
                assertThat(Long.parseLong(p.group(4))).as("granted to the attacker").isZero();
                figure("attack from " + (host.equals("x") ? "the stranger host" : "robot 2's host") + " "
                        + lan.address(host), s.group(0) + "; " + p.group(0));
            }

            // kill -9 of robot 3's RCS and its restart on its host
            ChildProcess victim = rcs.get(2);
            int robot = robotOf(victim);
            Instant killed = Instant.now();
            ProcessHandle.of(victim.pid()).ifPresent(ProcessHandle::destroyForcibly);
            assertThat(victim.awaitExit(Duration.ofSeconds(10))).isTrue();
            Instant restarted = Instant.now();
            List<String> sameRobot = new ArrayList<>(multicast);
            sameRobot.addAll(List.of("--robot", Integer.toString(robot)));
            ChildProcess again = m.rcs(3, "rcs-3b", a + ":" + PORTS.coach(), sameRobot);
            String taken = "robot " + robot + " is now commanded under permit epoch";
            await().atMost(WAIT).until(() -> stamps(sim, taken).size() >= 2);
            // given back while reserved for the host (the coach's grace period), else granted anew
            List<Instant> grants = stamps(coach, ": robot " + robot + " to ");
            Instant permitBack = grants.get(grants.size() - 1);
            assertThat(log(again)).contains("permit for robot " + robot);
            Instant firstAction = stamps(sim, taken).get(1);
            figure("kill -9 and restart of robot " + robot + "'s RCS on " + lan.address("r3"),
                    "permit back " + Duration.between(restarted, permitBack).toMillis() + " ms and first applied "
                            + "action " + Duration.between(restarted, firstAction).toMillis()
                            + " ms after the restart (" + Duration.between(killed, firstAction).toMillis()
                            + " ms after the kill)");
            rcs.set(2, again);

            // the restarted robot plays on: it answers frames again
            await().atMost(WAIT).until(() -> log(sim).contains("robot " + robot + " is now commanded"));
            m.supervisor.stop(List.of(sim)); // ends the match, writes the summary
            assertThat(Files.exists(dir.resolve("sim-summary.json"))).isTrue();
            m.supervisor.stop(rcs); // each prints its statistics on the way out
            m.supervisor.stop(List.of(coach, udpRelay, tcpRelay));

            JsonNode s = json(dir.resolve("sim-summary.json"));
            JsonNode auth = s.path("control").path("authenticated");
            figure("sim, authenticated actions", auth);
            assertThat(auth.path("unsigned").asLong()).as("unsigned refused").isEqualTo(sent[0]);
            assertThat(auth.path("bad_mac").asLong()).as("forged + another robot's key refused")
                    .isEqualTo(sent[1] + sent[3]);
            assertThat(auth.path("replayed").asLong()).as("replays refused").isEqualTo(sent[2]);
            assertThat(auth.path("old_permit").asLong()).isZero();
            assertThat(auth.path("new_permit").asLong()).as("five permits and the restarted one").isEqualTo(6);
            long framesRefused = 0;
            for (ChildProcess r : rcs) {
                Matcher f = Pattern.compile("frames refused \\(not from the vision endpoint\\) (\\d+)").matcher(log(r));
                assertThat(f.find()).as(r.name()).isTrue();
                framesRefused += Long.parseLong(f.group(1));
            }
            // the four robots that lived through the attacks refused all forged frames sent to them
            long restartedShare = sent[4] / 5;
            assertThat(framesRefused).as("forged frames refused by the RCSs").isEqualTo(sent[4] - restartedShare);
            Matcher c = Pattern.compile("permits declined (\\d+)").matcher(log(coach));
            assertThat(c.find()).isTrue();
            assertThat(Long.parseLong(c.group(1))).as("wrong and replayed answers declined")
                    .isEqualTo(permits[0] + permits[1]);
            JsonNode response = s.path("response_ms");
            figure("real-time LAN match with the secret, multicast vision, response ms (via the relay hop)",
                    "p50 " + response.path("p50") + ", p99 " + response.path("p99") + ", mean "
                            + response.path("mean") + "; actions applied " + s.path("actions_applied"));
            figure("forged frames sent / refused by the four RCSs that ran throughout",
                    sent[4] + " / " + framesRefused + " (+" + restartedShare + " to the killed one)");
            List<ChildProcess> checked = new ArrayList<>(rcs);
            checked.add(sim);
            checked.add(coach);
            assertCleanLogs(checked, List.of(Pattern.compile("refused action from /10\\.203\\.0\\.(66|12):"),
                    Pattern.compile("dropped (frame|datagram) from /10\\.203\\.0\\.(66|12):")));
        }
    }

    /** Runs a tool to its end and returns the line of its output that starts with {@code key}. */
    private static Matcher toolLine(ChildProcess tool, String regex) throws InterruptedException {
        assertThat(tool.awaitExit(Duration.ofSeconds(150))).as(tool.name() + " ends").isTrue();
        String out = log(tool);
        assertThat(tool.exitCode()).as(out).isZero();
        Matcher m = Pattern.compile(regex).matcher(out);
        assertThat(m.find()).as(out).isTrue();
        return m;
    }

    /** The RCS's exit line's frames refused under the secret, by cause. */
    private static Map<String, Long> framesRefusedUnderSecret(ChildProcess rcs) {
        Matcher f = Pattern.compile("under the secret \\{([^}]*)}").matcher(log(rcs));
        assertThat(f.find()).as(rcs.name() + ": " + log(rcs)).isTrue();
        Map<String, Long> m = new LinkedHashMap<>();
        Matcher kv = Pattern.compile("(\\w+)=(\\d+)").matcher(f.group(1));
        while (kv.find()) {
            m.put(kv.group(1), Long.parseLong(kv.group(2)));
        }
        assertThat(m).containsOnlyKeys("unsigned", "bad_mac", "old_session", "replayed");
        return m;
    }

    @Test
    @Timeout(480)
    void aRestartedSimulatorTakesNothingOfTheOldSessionAndItsRobotsAreBackAtOnce(TestInfo info) throws Exception {
        Path dir = fresh(info);
        MatchConfig config = realtime(1, 5.0, dir, null, STAMPED_LOGS);
        try (NetNamespaces lan = NetNamespaces.create(hosts()); LanMatch m = new LanMatch(lan, dir, config, true)) {
            String a = m.a();
            String vision = a + ":" + PORTS.vision();
            Path actionCapture = dir.resolve("actions.capture");
            Path frameCapture = dir.resolve("frames.capture");
            // headless: the match starts once the five robots have subscribed — signed for the session
            ChildProcess sim = m.sim(List.of());
            // 1. unauthenticated subscriptions naming every robot do not start the match
            Matcher claims = toolLine(m.tool("x", "claims", "claims", vision, "3"),
                    "CLAIMS sent=(\\d+) frames=(\\d+) started=(\\w+)");
            assertThat(claims.group(3)).as("the match started by unauthenticated subscriptions").isEqualTo("false");
            assertThat(Long.parseLong(claims.group(2))).as("frames are public: the claimant got them").isPositive();
            figure("unauthenticated subscriptions naming robots 6-10 before any RCS (sent / match started by them)",
                    claims.group(1) + " / no (" + claims.group(2) + " waiting frames received)");

            // the first run, played through an eavesdropper on the action path
            ChildProcess udpRelay = m.tool("a", "relay-udp", "relay-udp", "40102", "127.0.0.1:" + PORTS.action(),
                    actionCapture.toString());
            awaitLog(udpRelay, "relaying UDP");
            ChildProcess coach = m.coach("127.0.0.1:40102");
            List<ChildProcess> rcs = new ArrayList<>();
            for (int i = 1; i <= 5; i++) {
                rcs.add(m.rcs(i, "rcs-" + i, a + ":" + PORTS.coach(), List.of()));
            }
            await().atMost(WAIT).until(() -> Files.exists(actionCapture)
                    && Files.readAllLines(actionCapture).size() > 2000);
            toolLine(m.tool("x", "capture-frames", "capture-frames", vision, frameCapture.toString(), "200"),
                    "CAPTURED frames=200");

            // 2. kill -9 of the simulator, restarted at once with the same secret and ports
            ProcessHandle.of(sim.pid()).ifPresent(ProcessHandle::destroyForcibly);
            assertThat(sim.awaitExit(Duration.ofSeconds(10))).isTrue();
            Instant restarted = Instant.now();
            // the replayer is there from the restarted simulator's first frame on, claiming all five robots
            ChildProcess replayer = m.tool("x", "replay-restart", "replay-restart", vision,
                    a + ":" + PORTS.action(), actionCapture.toString(), "1000");
            ChildProcess sim2 = m.sim("sim-2", dir.resolve("sim-2-summary.json"), List.of());
            String taken = "is now commanded under permit epoch";
            await().atMost(WAIT).until(() -> stamps(sim2, taken).size() >= 5);
            Instant listening = stamps(sim2, "vision system listening").get(0);
            List<Long> firstApplied = new ArrayList<>();
            for (Instant t : stamps(sim2, taken).subList(0, 5)) {
                firstApplied.add(Duration.between(listening, t).toMillis());
            }
            figure("kill -9 of the simulator, restart with the same secret and ports: first applied action of each "
                    + "robot, ms after the new simulator's sockets opened", firstApplied + " (process started "
                    + Duration.between(restarted, listening).toMillis() + " ms before its sockets opened)");
            Matcher replayed = toolLine(replayer, "REPLAYED sent=(\\d+) claims=(\\d+) frames=(\\d+)");
            long replays = Long.parseLong(replayed.group(1));
            assertThat(replays).as("captured actions replayed under the same frame numbers").isEqualTo(1000);

            // 3. frames with the simulator's address and port (a source NAT rule on the attacker's host): unsigned
            //    with huge frame numbers, the first run's, and this run's sent again late
            List<String> targets = new ArrayList<>();
            for (int i = 1; i <= 5; i++) {
                Matcher port = Pattern.compile("vision frames arriving from \\S+ on port (\\d+)")
                        .matcher(log(rcs.get(i - 1)));
                assertThat(port.find()).isTrue();
                targets.add(lan.address("r" + i) + ":" + port.group(1));
            }
            lan.spoofSource("x", 45000, a, PORTS.vision());
            Matcher spoofed = toolLine(m.tool("x", "spoof-frames", "spoof-frames", vision, frameCapture.toString(),
                    String.join(",", targets), "45000", "100"),
                    "SPOOFED unsigned=(\\d+) old_session=(\\d+) replayed=(\\d+)");
            // still playing: every robot answers frames of the new session
            long appliedBefore = stamps(sim2, taken).size();
            m.supervisor.stop(List.of(sim2));
            m.supervisor.stop(rcs);
            m.supervisor.stop(List.of(coach, udpRelay));

            JsonNode s = json(dir.resolve("sim-2-summary.json"));
            JsonNode auth = s.path("control").path("authenticated");
            figure("restarted simulator, authenticated actions", auth);
            assertThat(auth.path("bad_mac").asLong()).as("every replay of the first run refused").isEqualTo(replays);
            assertThat(auth.path("new_permit").asLong()).as("each robot's holder once, nobody else")
                    .isEqualTo(appliedBefore).isEqualTo(5);
            assertThat(auth.path("unsigned").asLong() + auth.path("replayed").asLong()
                    + auth.path("old_permit").asLong()).isZero();
            figure("claims of all five robots by the replayer's unauthenticated subscriptions (sent / counted as "
                    + "unauthenticated by the restarted simulator, with the RCSs' first unsigned ones)",
                    replayed.group(2) + " / " + s.path("control").path("subscriptions_unauthenticated").asLong());
            figure("replays into the restarted simulator (sent / refused / applied)",
                    replays + " / " + auth.path("bad_mac").asLong() + " / "
                            + (replays - auth.path("bad_mac").asLong()));
            Map<String, Long> refused = new LinkedHashMap<>();
            for (ChildProcess r : rcs) {
                framesRefusedUnderSecret(r).forEach((k, v) -> refused.merge(k, v, Long::sum));
            }
            long[] sent = {Long.parseLong(spoofed.group(1)), Long.parseLong(spoofed.group(2)),
                    Long.parseLong(spoofed.group(3))};
            assertThat(refused.get("unsigned")).as("unsigned forged frames refused").isEqualTo(sent[0]);
            assertThat(refused.get("old_session")).as("the first run's frames refused").isEqualTo(sent[1]);
            assertThat(refused.get("replayed")).as("late copies refused").isEqualTo(sent[2]);
            assertThat(refused.get("bad_mac")).isZero();
            long decidedOnForged = Files.readAllLines(actionCapture).stream()
                    .filter(l -> l.matches("CH 7;TAG \\d{13,};.*")).count();
            assertThat(decidedOnForged).as("actions answering a forged frame number").isZero();
            figure("frames with the simulator's forged source address (sent / refused by the RCSs / decided on)",
                    "unsigned huge numbers " + sent[0] + " / " + refused.get("unsigned") + " / " + decidedOnForged
                            + "; first run's " + sent[1] + " / " + refused.get("old_session") + " / 0; late copies "
                            + sent[2] + " / " + refused.get("replayed") + " / 0");
        }
    }

    private static int robotOf(ChildProcess rcs) {
        Matcher m = Pattern.compile("permit for robot (\\d+)").matcher(log(rcs));
        assertThat(m.find()).isTrue();
        return Integer.parseInt(m.group(1));
    }

    /** A headless real-time match with the simulator's own timeouts (no time-out of the whole match). */
    private static MatchConfig realtime(long seed, double minutes, Path dir, Path record, List<String> javaOpts) {
        return new MatchConfig.Builder().noTimeout().build().with(b -> b.seed(seed)
                .minutes(minutes)
                .clock(org.smas.sim.ClockMode.REALTIME)
                .logDir(dir)
                .record(record)
                .javaOpts(javaOpts)
                .lockstepTimeoutMs(null)
                .failsafeMs(null)
                .answerTimeoutMs(null));
    }
}
