package org.smas.tests.lan;

import java.io.IOException;
import java.io.PrintWriter;
import java.net.InetSocketAddress;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.locks.LockSupport;
import org.smas.protocol.ActionAuth;
import org.smas.protocol.ActionOp;
import org.smas.protocol.DeclineReason;
import org.smas.protocol.Endpoint;
import org.smas.protocol.GameState;
import org.smas.protocol.Message;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.PermitDecline;
import org.smas.protocol.PermitGrant;
import org.smas.protocol.PermitRequest;
import org.smas.protocol.ProtocolCodec;
import org.smas.protocol.RobotAction;
import org.smas.protocol.SeenObject;
import org.smas.protocol.VisionFrame;
import org.smas.transport.ConnectionHandler;
import org.smas.transport.TcpClientTransport;
import org.smas.transport.TcpConnection;
import org.smas.transport.TcpServerTransport;
import org.smas.transport.UdpTransport;

/**
 * The eavesdropper and the stranger of the LAN test, run inside a namespace ({@code ip netns exec}):
 * <ul>
 *   <li>{@code relay-udp PORT TARGET CAPTURE} and {@code relay-tcp PORT TARGET CAPTURE}: a hop on the path that
 *       forwards every message and writes it to a capture file (an eavesdropper that sees every packet);</li>
 *   <li>{@code attack SIM COACH UDP_CAPTURE TCP_CAPTURE FRAME_TARGETS}: from its own sockets, forged, unsigned and
 *       replayed actions, actions re-addressed to another robot, forged vision frames, and permit requests with a
 *       wrong or a replayed answer; prints one {@code SENT key=value ...} line and one {@code PERMITS ...} line.</li>
 * </ul>
 * Every socket is a project transport (Netty). Sends are paced so that the kernel drops none.
 */
public final class LanTool {
    private static final ProtocolCodec CODEC = new ProtocolCodec();

    private LanTool() {
    }

    public static void main(String[] args) throws Exception {
        switch (args[0]) {
            case "relay-udp" -> relayUdp(Integer.parseInt(args[1]), endpoint(args[2]), Path.of(args[3]));
            case "relay-tcp" -> relayTcp(Integer.parseInt(args[1]), endpoint(args[2]), Path.of(args[3]));
            case "attack" -> attack(endpoint(args[1]), endpoint(args[2]), Path.of(args[3]), Path.of(args[4]),
                    args.length > 5 ? args[5] : "");
            case "claims" -> RestartAttacks.claims(endpoint(args[1]), Integer.parseInt(args[2]));
            case "capture-frames" -> RestartAttacks.captureFrames(endpoint(args[1]), Path.of(args[2]),
                    Integer.parseInt(args[3]));
            case "replay-restart" -> RestartAttacks.replayIntoRestart(endpoint(args[1]), endpoint(args[2]),
                    Path.of(args[3]), Integer.parseInt(args[4]));
            case "spoof-frames" -> RestartAttacks.spoofFrames(endpoint(args[1]), Path.of(args[2]), args[3],
                    Integer.parseInt(args[4]), Integer.parseInt(args[5]));
            default -> throw new IllegalArgumentException("unknown mode " + args[0]);
        }
    }

    static InetSocketAddress endpoint(String s) {
        Endpoint e = Endpoint.parse(s);
        return new InetSocketAddress(e.host(), e.port());
    }

    private static PrintWriter capture(Path file) throws IOException {
        return new PrintWriter(Files.newBufferedWriter(file, StandardCharsets.US_ASCII), true);
    }

    private static void relayUdp(int port, InetSocketAddress target, Path file) throws Exception {
        PrintWriter out = capture(file);
        UdpTransport forward = UdpTransport.bind(null, 0, null);
        UdpTransport in = UdpTransport.bind(null, port, (m, sender) -> {
            forward.send(m, target);
            synchronized (out) {
                out.println(CODEC.encode(m));
            }
        });
        System.out.println("relaying UDP " + in.localPort() + " to " + target);
        new CountDownLatch(1).await();
    }

    private static void relayTcp(int port, InetSocketAddress target, Path file) throws Exception {
        PrintWriter out = capture(file);
        ExecutorService worker = Executors.newSingleThreadExecutor();
        TcpServerTransport server = TcpServerTransport.start("0.0.0.0", port, new ConnectionHandler() {
            private final java.util.Map<TcpConnection, TcpClientTransport> peers = new java.util.concurrent.ConcurrentHashMap<>();

            @Override
            public void onConnect(TcpConnection rcs) {
                worker.execute(() -> {
                    try {
                        peers.put(rcs, TcpClientTransport.connect(target.getHostString(), target.getPort(),
                                (coach, m) -> {
                                    rcs.send(m);
                                    synchronized (out) {
                                        out.println("<" + CODEC.encode(m));
                                    }
                                }));
                    } catch (IOException e) {
                        rcs.close();
                    }
                });
            }

            @Override
            public void onMessage(TcpConnection rcs, Message m) {
                worker.execute(() -> {
                    TcpClientTransport c = peers.get(rcs);
                    if (c != null) {
                        c.send(m);
                        synchronized (out) {
                            out.println(">" + CODEC.encode(m));
                        }
                    }
                });
            }

            @Override
            public void onDisconnect(TcpConnection rcs) {
                worker.execute(() -> {
                    TcpClientTransport c = peers.remove(rcs);
                    if (c != null) {
                        c.close();
                    }
                });
            }
        });
        System.out.println("relaying TCP " + server.localPort() + " to " + target);
        new CountDownLatch(1).await();
    }

    static void pace() {
        LockSupport.parkNanos(300_000);
    }

    private static void attack(InetSocketAddress sim, InetSocketAddress coach, Path udpCapture, Path tcpCapture,
                               String frameTargets) throws Exception {
        List<RobotAction> captured = new ArrayList<>();
        for (String line : Files.readAllLines(udpCapture, StandardCharsets.US_ASCII)) {
            try {
                if (CODEC.decode(line) instanceof RobotAction a && a.auth() != null) {
                    captured.add(a);
                }
            } catch (org.smas.protocol.ProtocolException e) {
                // a half-written last line
            }
        }
        if (captured.size() < 200) {
            throw new IllegalStateException("only " + captured.size() + " captured actions");
        }
        UdpTransport udp = UdpTransport.bind(null, 0, null);
        int n = 200;
        long recentTag = captured.get(captured.size() - 1).tag();
        // 1. unsigned actions, for every robot of the team
        for (int i = 0; i < n; i++) {
            udp.send(new RobotAction(recentTag, ObjectIds.WEST_FIRST + i % 5, 0, 1, ActionOp.MOVE_AND_KICK, -1), sim);
            pace();
        }
        // 2. forged MACs on a captured permit epoch and a higher counter
        for (int i = 0; i < n; i++) {
            RobotAction c = captured.get(captured.size() - 1 - i % 50);
            String mac = String.format("%024x", (long) i * 7919L + 12345L);
            udp.send(new RobotAction(recentTag, c.robotId(), 0, 1, ActionOp.MOVE_AND_KICK, -1, 0,
                    new ActionAuth(c.auth().epoch(), c.auth().counter() + 1_000_000 + i, mac)), sim);
            pace();
        }
        // 3. replays: captured actions sent again unchanged
        for (int i = 0; i < n; i++) {
            udp.send(captured.get(i % captured.size()), sim);
            pace();
        }
        // 4. another robot's key: a captured signed action of robot r re-addressed to robot r+1
        for (int i = 0; i < n; i++) {
            RobotAction c = captured.get(captured.size() - 1 - i);
            int other = ObjectIds.WEST_FIRST + (c.robotId() - ObjectIds.WEST_FIRST + 1) % 5;
            udp.send(new RobotAction(c.tag(), other, c.steer(), c.speed(), c.op(), c.decisionMicros(), 0, c.auth()), sim);
            pace();
        }
        // 5. forged vision frames at every robot's frame port
        int frames = 0;
        for (String t : frameTargets.split(",")) {
            if (t.isBlank()) {
                continue;
            }
            InetSocketAddress to = endpoint(t);
            for (int i = 0; i < 400; i++) {
                udp.send(forgedFrame(recentTag + 1 + i), to);
                frames++;
                pace();
            }
        }
        System.out.println("SENT unsigned=" + n + " forged=" + n + " replayed=" + n + " other_key=" + n
                + " frames=" + frames);
        permits(coach, tcpCapture);
        udp.close();
    }

    static VisionFrame forgedFrame(long tag) {
        List<SeenObject> objects = new ArrayList<>();
        for (int id = ObjectIds.BALL; id <= ObjectIds.EAST_LAST; id++) {
            objects.add(new SeenObject(id, ObjectIds.flagOf(id), 0.5, 0.1, 0));
        }
        return new VisionFrame(tag, 0, 0, objects, tag, -1, GameState.RUNNING, false);
    }

    /** Ten wrong answers and ten replayed captured answers; counts the declines and grants. */
    private static void permits(InetSocketAddress coach, Path tcpCapture) throws Exception {
        List<PermitRequest> answers = new ArrayList<>();
        for (String line : Files.readAllLines(tcpCapture, StandardCharsets.US_ASCII)) {
            if (line.startsWith(">")) {
                try {
                    if (CODEC.decode(line.substring(1)) instanceof PermitRequest r && r.proof() != null) {
                        answers.add(r);
                    }
                } catch (org.smas.protocol.ProtocolException e) {
                    // a half-written last line
                }
            }
        }
        if (answers.isEmpty()) {
            throw new IllegalStateException("no captured permit answer");
        }
        AtomicInteger declined = new AtomicInteger();
        AtomicInteger granted = new AtomicInteger();
        AtomicInteger challenges = new AtomicInteger();
        int wrong = 0;
        int replayed = 0;
        List<TcpClientTransport> open = new ArrayList<>();
        for (int i = 0; i < 10; i++) {
            String nonce = org.smas.auth.Hmac.nonce();
            String guess = String.format("%032x", i + 1L);
            CountDownLatch done = new CountDownLatch(1);
            TcpClientTransport t = TcpClientTransport.connect(coach.getHostString(), coach.getPort(), (c, m) -> {
                if (m instanceof PermitDecline d && d.reason() == DeclineReason.CHALLENGE) {
                    challenges.incrementAndGet();
                    c.send(new PermitRequest(2, 0, "stranger", null, nonce, guess));
                } else if (m instanceof PermitDecline) {
                    declined.incrementAndGet();
                    done.countDown();
                } else if (m instanceof PermitGrant) {
                    granted.incrementAndGet();
                    done.countDown();
                }
            });
            open.add(t);
            t.send(new PermitRequest(1, 0, "stranger", null, nonce, null));
            wrong++;
            done.await(10, TimeUnit.SECONDS);
        }
        for (int i = 0; i < 10; i++) {
            PermitRequest captured = answers.get(i % answers.size());
            CountDownLatch done = new CountDownLatch(1);
            boolean withChallenge = i % 2 == 1;
            TcpClientTransport t = TcpClientTransport.connect(coach.getHostString(), coach.getPort(), (c, m) -> {
                if (m instanceof PermitDecline d && d.reason() == DeclineReason.CHALLENGE) {
                    challenges.incrementAndGet();
                    c.send(captured); // the captured answer to another challenge
                } else if (m instanceof PermitDecline) {
                    declined.incrementAndGet();
                    done.countDown();
                } else if (m instanceof PermitGrant) {
                    granted.incrementAndGet();
                    done.countDown();
                }
            });
            open.add(t);
            if (withChallenge) {
                // ask anew with the captured nonce, then answer the fresh challenge with the captured answer
                t.send(new PermitRequest(1, captured.wantedId(), captured.name(), null, captured.nonce(), null));
            } else {
                t.send(captured); // the captured answer straight away, on a connection that has no challenge
            }
            replayed++;
            done.await(10, TimeUnit.SECONDS);
        }
        open.forEach(TcpClientTransport::close);
        System.out.println("PERMITS wrong=" + wrong + " replayed=" + replayed + " declined=" + declined.get()
                + " granted=" + granted.get() + " challenges=" + challenges.get());
    }
}
