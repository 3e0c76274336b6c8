package org.smas.coach;

import static org.assertj.core.api.Assertions.assertThat;
import static org.awaitility.Awaitility.await;

import java.io.InputStream;
import java.io.OutputStream;
import java.net.InetSocketAddress;
import java.net.Socket;
import java.nio.charset.StandardCharsets;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Executors;
import java.util.concurrent.ScheduledExecutorService;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.smas.coach.instructions.Broadcaster;
import org.smas.protocol.CoachInstruction;
import org.smas.protocol.DeclineReason;
import org.smas.protocol.Endpoint;
import org.smas.protocol.PermitDecline;
import org.smas.protocol.PermitRequest;
import org.smas.protocol.Side;
import org.smas.transport.ConnectionHandler;
import org.smas.transport.TcpClientTransport;
import org.smas.transport.TcpConnection;
import org.smas.transport.fault.FaultInjector;
import org.smas.transport.fault.FaultSpec;

/** Bad peers at the permit server, and faults on the instruction channel. */
class CoachHardeningTest {
    private static final Duration WAIT = Duration.ofSeconds(15);
    private final List<AutoCloseable> open = new ArrayList<>();
    private final ScheduledExecutorService loop = Executors.newSingleThreadScheduledExecutor();

    @AfterEach
    void closeAll() throws Exception {
        for (int i = open.size() - 1; i >= 0; i--) {
            open.get(i).close();
        }
        loop.shutdownNow();
    }

    private <T extends AutoCloseable> T keep(T t) {
        open.add(t);
        return t;
    }

    private Coach coach(CoachConfig.Builder b) throws Exception {
        FakeVision vision = keep(new FakeVision());
        return keep(Coach.start(b.port(0).vision(vision.endpoint()).sim(new Endpoint("127.0.0.1", 40123)).build()));
    }

    private static CoachInstruction instruction(long tag) {
        return new CoachInstruction(tag, -1, null, List.of());
    }

    @Test
    void lostInstructionsAreNeverWrittenAndDelayedOnesKeepTheirOrder() {
        Broadcaster lossy = new Broadcaster(Side.WEST);
        FakeConnection a = new FakeConnection("127.0.0.1", 1);
        lossy.attach(6, a, 0);
        lossy.injectFaults(new FaultInjector(FaultSpec.parse("loss=1"), 1, loop));
        for (int i = 0; i < 20; i++) {
            lossy.broadcast(instruction(i));
        }
        assertThat(a.sent).isEmpty();

        Broadcaster slow = new Broadcaster(Side.WEST);
        FakeConnection b = new FakeConnection("127.0.0.1", 2);
        slow.attach(7, b, 0);
        slow.injectFaults(new FaultInjector(FaultSpec.parse("delay=5ms,jitter=3ms"), 1, loop));
        for (int i = 0; i < 50; i++) {
            slow.broadcast(instruction(i));
        }
        await().atMost(WAIT).until(() -> b.sent.size() == 50);
        assertThat(b.sent).extracting(m -> ((CoachInstruction) m).tag()).isSorted();
        assertThat(slow.sent(7)).isEqualTo(50);
    }

    @Test
    @Timeout(60)
    void silentHalfOpenOversizedAndManyConnectionsDoNotStopThePermitServer() throws Exception {
        Coach coach = coach(CoachConfig.builder().idleMillis(400));
        InetSocketAddress at = new InetSocketAddress("127.0.0.1", coach.port());
        List<Socket> crowd = new ArrayList<>();
        try {
            for (int i = 0; i < 100; i++) {
                Socket s = new Socket();
                s.connect(at, 5000);
                crowd.add(s);
                if (i % 3 == 0) {
                    s.getOutputStream().write(("CH 7;TAG 1;" + "9".repeat(6000) + "\n").getBytes(StandardCharsets.US_ASCII));
                } else if (i % 3 == 1) {
                    s.getOutputStream().write("garbage;\n\u00ff\u00fe\n".getBytes(StandardCharsets.ISO_8859_1));
                } else {
                    s.shutdownOutput(); // half-open
                }
            }
            // a real robot is still served while the crowd is there
            FakeRobot robot = keep(new FakeRobot(coach.port())).ask(0);
            await().atMost(WAIT).until(() -> robot.grant() != null);
            // and the silent ones are closed by the coach
            Socket silent = crowd.get(1);
            silent.setSoTimeout(10_000);
            InputStream in = silent.getInputStream();
            int r;
            do {
                r = in.read();
            } while (r >= 0);
            await().atMost(WAIT).until(() -> coach.permitTraffic().idleClosed() >= 60);
            assertThat(coach.permitTraffic().oversized()).isGreaterThanOrEqualTo(30);
            assertThat(coach.permitTraffic().malformed() + coach.permitTraffic().nonAscii()).isGreaterThanOrEqualTo(60);
            assertThat(coach.inputSummary()).contains("idle connections closed");
        } finally {
            for (Socket s : crowd) {
                s.close();
            }
        }
    }

    @Test
    @Timeout(30)
    void aWrongSecretIsDeclinedAndCounted() throws Exception {
        Coach coach = coach(CoachConfig.builder().secret("team-7-secret"));
        List<PermitDecline> declines = new java.util.concurrent.CopyOnWriteArrayList<>();
        TcpClientTransport tcp = keep(TcpClientTransport.connect("127.0.0.1", coach.port(), new ConnectionHandler() {
            @Override
            public void onMessage(TcpConnection connection, org.smas.protocol.Message message) {
                if (message instanceof PermitDecline d) {
                    declines.add(d);
                }
            }
        }));
        tcp.send(new PermitRequest(1, 0, "intruder", "team-8"));
        tcp.send(new PermitRequest(2, 0, "intruder", null));
        await().atMost(WAIT).until(() -> declines.size() == 2);
        assertThat(declines).allSatisfy(d -> assertThat(d.reason()).isEqualTo(DeclineReason.BAD_SECRET));
        assertThat(coach.stats().permitsDeclined()).isEqualTo(2);
        assertThat(coach.permitsHeld()).isZero();
    }

    @Test
    @Timeout(30)
    void permitsAreWonByChallengeResponseAndAWrongOrReplayedAnswerIsDeclined() throws Exception {
        org.smas.auth.TeamSecret secret = org.smas.auth.TeamSecret.of("team-7-secret");
        Coach coach = coach(CoachConfig.builder().secret("team-7-secret"));
        List<org.smas.protocol.Message> got = new java.util.concurrent.CopyOnWriteArrayList<>();
        ConnectionHandler collect = new ConnectionHandler() {
            @Override
            public void onMessage(TcpConnection connection, org.smas.protocol.Message message) {
                got.add(message);
            }
        };
        // a wrong answer
        TcpClientTransport wrong = keep(TcpClientTransport.connect("127.0.0.1", coach.port(), collect));
        String n1 = org.smas.auth.Hmac.nonce();
        wrong.send(new PermitRequest(1, 0, "rcs-1", null, n1, null));
        await().atMost(WAIT).until(() -> got.size() == 1);
        PermitDecline c1 = (PermitDecline) got.get(0);
        assertThat(c1.reason()).isEqualTo(DeclineReason.CHALLENGE);
        assertThat(c1.challenge()).hasSize(32);
        wrong.send(new PermitRequest(2, 0, "rcs-1", null, n1,
                org.smas.auth.PermitAuth.answer(org.smas.auth.TeamSecret.of("team-8-secret"), c1.challenge(), n1, 0,
                        "rcs-1")));
        await().atMost(WAIT).until(() -> got.size() == 2);
        assertThat(((PermitDecline) got.get(1)).reason()).isEqualTo(DeclineReason.BAD_SECRET);

        // the right answer: a grant with an epoch and the coach's proof
        got.clear();
        TcpClientTransport right = keep(TcpClientTransport.connect("127.0.0.1", coach.port(), collect));
        String n2 = org.smas.auth.Hmac.nonce();
        right.send(new PermitRequest(1, 0, "rcs-2", null, n2, null));
        await().atMost(WAIT).until(() -> got.size() == 1);
        String c2 = ((PermitDecline) got.get(0)).challenge();
        PermitRequest answer = new PermitRequest(2, 0, "rcs-2", null, n2,
                org.smas.auth.PermitAuth.answer(secret, c2, n2, 0, "rcs-2"));
        right.send(answer);
        await().atMost(WAIT).until(() -> got.stream().anyMatch(m -> m instanceof org.smas.protocol.PermitGrant));
        org.smas.protocol.PermitGrant grant = got.stream().filter(m -> m instanceof org.smas.protocol.PermitGrant)
                .map(m -> (org.smas.protocol.PermitGrant) m).findFirst().orElseThrow();
        assertThat(grant.auth()).isNotNull();
        assertThat(org.smas.auth.PermitAuth.grantIsGenuine(secret, c2, n2, grant.robotId(), grant.auth().epoch(),
                grant.auth().proof())).isTrue();

        // an eavesdropper replays that answer on its own connection: declined
        got.clear();
        TcpClientTransport replay = keep(TcpClientTransport.connect("127.0.0.1", coach.port(), collect));
        replay.send(answer);
        replay.send(new PermitRequest(3, 0, "rcs-2", null, n2, null));
        await().atMost(WAIT).until(() -> got.size() == 2);
        replay.send(answer);
        await().atMost(WAIT).until(() -> got.size() == 3);
        assertThat(got).extracting(m -> ((PermitDecline) m).reason())
                .containsExactly(DeclineReason.BAD_SECRET, DeclineReason.CHALLENGE, DeclineReason.BAD_SECRET);
        assertThat(coach.permitsHeld()).isEqualTo(1);
        assertThat(coach.stats().permitsDeclined()).isEqualTo(3);
    }
}
