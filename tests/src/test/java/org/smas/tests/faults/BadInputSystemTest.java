package org.smas.tests.faults;

import static org.assertj.core.api.Assertions.assertThat;
import static org.awaitility.Awaitility.await;
import static org.smas.tests.faults.FaultTestSupport.INSTALL;
import static org.smas.tests.faults.FaultTestSupport.figure;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.InputStream;
import java.net.DatagramPacket;
import java.net.DatagramSocket;
import java.net.InetSocketAddress;
import java.net.Socket;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestInfo;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.extension.ExtendWith;
import org.smas.protocol.ActionOp;
import org.smas.protocol.Message;
import org.smas.protocol.PermitDecline;
import org.smas.protocol.PermitRequest;
import org.smas.protocol.RobotAction;
import org.smas.match.launch.ChildProcess;
import org.smas.transport.ConnectionHandler;
import org.smas.transport.TcpClientTransport;
import org.smas.transport.TcpConnection;
import org.smas.transport.UdpTransport;

/**
 * Bad input at running processes (a team with a secret): garbage datagrams at the simulator's two ports,
 * well-formed actions from a stranger for a permitted robot, and at the coach a hundred connections —
 * oversized lines, garbage, half-open and idle ones, wrong secrets. Nothing crashes, the match plays on,
 * every refusal is counted (and logged with its source), idle connections time out.
 */
@Tag("system")
@ExtendWith(FaultTestSupport.class)
class BadInputSystemTest {
    private static final String SECRET = "team-7-secret";

    private static byte[] ascii(String s) {
        return s.getBytes(StandardCharsets.ISO_8859_1);
    }

    @Test
    @Timeout(240)
    void garbageStrangersAndFloodsAreRefusedCountedAndPlayGoesOn(TestInfo info) throws Exception {
        Path dir = FaultTestSupport.fresh(info);
        List<String> coachExtra = List.of("--secret", SECRET, "--idle-ms", "1500");
        try (LiveMatch m = new LiveMatch(INSTALL, dir, "remote", 5, List.of("--secret", SECRET), coachExtra,
                List.of("--secret", SECRET))) {
            m.startSim();
            ChildProcess coach = m.startCoach("coach");
            List<ChildProcess> rcs = new ArrayList<>();
            for (int i = 1; i <= 5; i++) {
                rcs.add(m.startRcs(i, "rcs-" + i));
            }
            await().atMost(LiveMatch.WAIT).until(() -> rcs.stream().allMatch(r -> LiveMatch.robotOf(r).isPresent()));
            int target = LiveMatch.robotOf(rcs.get(0)).orElseThrow();
            try (FrameWatch watch = new FrameWatch(m.ports.vision());
                 DatagramSocket raw = new DatagramSocket();
                 UdpTransport stranger = UdpTransport.bind("127.0.0.1", 0, null)) {
                await().atMost(LiveMatch.WAIT).until(() -> watch.running() && watch.tick() > 40);
                InetSocketAddress actions = new InetSocketAddress("127.0.0.1", m.ports.action());
                InetSocketAddress vision = new InetSocketAddress("127.0.0.1", m.ports.vision());

                // a stranger commanding a permitted robot with well-formed actions, twenty a tick, so the socket's
                // buffer is not what refuses them (a flood arriving at once can overflow it on a loaded machine)
                for (int i = 0; i < 200; i++) {
                    stranger.send(new RobotAction(Math.max(1, watch.tick() - 2), target, 0, 1, ActionOp.MOVE_AND_KICK, -1),
                            actions);
                    if (i % 20 == 19) {
                        long now = watch.tick();
                        await().atMost(LiveMatch.WAIT).until(() -> watch.tick() > now);
                    }
                }

                // garbage datagrams at both simulator ports
                byte[][] garbage = {ascii("CH 7;TAG x;ID 6 0 1 10;"), {(byte) 0xC3, (byte) 0xA9, 0, 10},
                        ascii("CH 9;TAG 1;"), ascii("x".repeat(6000)), ascii(";;;;"), new byte[0]};
                int sent = 0;
                for (int i = 0; i < 200; i++) {
                    for (byte[] g : garbage) {
                        raw.send(new DatagramPacket(g, g.length, actions));
                        raw.send(new DatagramPacket(g, g.length, vision));
                        sent++;
                    }
                }
                // a hundred connections at the coach
                InetSocketAddress coachAt = new InetSocketAddress("127.0.0.1", m.ports.coach());
                List<Socket> crowd = new ArrayList<>();
                List<Socket> idle = new ArrayList<>();
                try {
                    for (int i = 0; i < 100; i++) {
                        Socket s = new Socket();
                        s.connect(coachAt, 5000);
                        crowd.add(s);
                        switch (i % 5) {
                            case 0 -> s.getOutputStream().write(ascii("CH 7;TAG 1;PQ 0;NM " + "n".repeat(10_000) + "\n"));
                            case 1 -> s.getOutputStream().write(ascii("garbage\n\u00ff\u00fe\n;;\n"));
                            case 2 -> s.shutdownOutput();
                            case 3 -> idle.add(s);
                            default -> s.close();
                        }
                    }
                    AtomicInteger badSecret = new AtomicInteger();
                    List<TcpClientTransport> intruders = new ArrayList<>();
                    for (int i = 0; i < 10; i++) {
                        TcpClientTransport t = TcpClientTransport.connect("127.0.0.1", m.ports.coach(), new ConnectionHandler() {
                            @Override
                            public void onMessage(TcpConnection c, Message msg) {
                                if (msg instanceof PermitDecline d && d.reason() == org.smas.protocol.DeclineReason.BAD_SECRET) {
                                    badSecret.incrementAndGet();
                                }
                            }
                        });
                        intruders.add(t);
                        t.send(new PermitRequest(1, target, "intruder", "guess-" + i));
                    }
                    await().atMost(LiveMatch.WAIT).until(() -> badSecret.get() == 10);
                    intruders.forEach(TcpClientTransport::close);

                    // idle connections are closed by the coach
                    long t0 = System.nanoTime();
                    for (Socket s : idle) {
                        s.setSoTimeout(20_000);
                        InputStream in = s.getInputStream();
                        while (in.read() >= 0) {
                            // the coach's heartbeats, until it closes
                        }
                    }
                    figure("coach: idle connections closed after (idle timeout 1500 ms)",
                            (System.nanoTime() - t0) / 1_000_000 + " ms for the last of " + idle.size());
                } finally {
                    for (Socket s : crowd) {
                        s.close();
                    }
                }

                // valid play continues: the frames go on, every robot still moves
                long tick = watch.tick();
                double[][] before = new double[5][];
                for (int k = 0; k < 5; k++) {
                    before[k] = watch.position(6 + k);
                }
                await().atMost(LiveMatch.WAIT).until(() -> watch.tick() > tick + 80);
                int moving = 0;
                for (int k = 0; k < 5; k++) {
                    double[] now = watch.position(6 + k);
                    if (Math.abs(now[0] - before[k][0]) + Math.abs(now[1] - before[k][1]) > 1e-6) {
                        moving++;
                    }
                }
                assertThat(moving).isGreaterThanOrEqualTo(3);
                assertThat(rcs).allMatch(ChildProcess::isAlive);
                assertThat(coach.isAlive()).isTrue();
                figure("garbage datagrams sent", sent * 2 + " (" + sent + " per port)");
            }

            m.supervisor.stop(List.of(m.sim, coach));
            JsonNode s = FaultTestSupport.json(m.simSummary());
            JsonNode actionPort = s.path("input_rejected").path("action_port");
            JsonNode visionPort = s.path("input_rejected").path("vision_port");
            // UDP on a loaded machine may lose a few of the datagrams before any process sees them
            assertThat(actionPort.path("malformed").asLong()).isGreaterThanOrEqualTo(300);
            assertThat(actionPort.path("non_ascii").asLong()).isGreaterThanOrEqualTo(150);
            assertThat(actionPort.path("unknown_channel").asLong()).isGreaterThanOrEqualTo(150);
            assertThat(actionPort.path("oversized").asLong()).isGreaterThanOrEqualTo(150);
            assertThat(visionPort.path("malformed").asLong() + visionPort.path("non_ascii").asLong()
                    + visionPort.path("unknown_channel").asLong() + visionPort.path("oversized").asLong())
                    .isGreaterThanOrEqualTo(750);
            // every stranger's action the simulator reads must be refused and counted (a few may be lost): with the
            // secret on every process (an RCS with one takes only frames signed for the simulator's session) an
            // unsigned action is refused before it reaches the match
            long refused = s.path("control").path("authenticated").path("unsigned").asLong();
            assertThat(refused).isGreaterThanOrEqualTo(150);
            figure("sim refused input", s.path("input_rejected") + ", control " + s.path("control"));
            String simLog = Files.readString(m.sim.log());
            assertThat(simLog).contains("dropped datagram from /127.0.0.1:").contains("refused action from /127.0.0.1:")
                    .contains("robot " + target + ": not signed");

            String coachLog = LiveMatch.log(coach);
            Matcher c = Pattern.compile("coach: refused input (\\d+) malformed, (\\d+) oversized, (\\d+) non-ASCII, "
                    + "(\\d+) unknown-channel lines; (\\d+) idle connections closed; permits declined (\\d+)")
                    .matcher(coachLog);
            assertThat(c.find()).as(coachLog).isTrue();
            figure("coach refused input", c.group(0));
            assertThat(Long.parseLong(c.group(2))).as("oversized").isGreaterThanOrEqualTo(20);
            assertThat(Long.parseLong(c.group(1)) + Long.parseLong(c.group(3))).as("malformed + non-ASCII")
                    .isGreaterThanOrEqualTo(40);
            assertThat(Long.parseLong(c.group(5))).as("idle closed").isGreaterThanOrEqualTo(20);
            assertThat(Long.parseLong(c.group(6))).as("wrong secrets declined").isGreaterThanOrEqualTo(10);
            // every permit went to one of our five robots (a robot idle-closed on a loaded machine gets its id back)
            assertThat(coachLog.lines().filter(l -> l.contains("permit granted: ") || l.contains("permit given back: ")))
                    .as("permits").isNotEmpty().allMatch(l -> l.matches(".*\\(rcs-[1-5]\\).*"));
            assertThat(coachLog.lines().filter(l -> l.contains("permit granted: "))).as("first grants")
                    .hasSizeGreaterThanOrEqualTo(5);

            Path out = dir.resolve("replay.txt");
            assertThat(FaultTestSupport.replay(m.config.outputs().record(), out)).as(Files.readString(out)).isZero();
        }
    }
}
