package org.smas.tests.lan;

import java.io.PrintWriter;
import java.net.InetSocketAddress;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ConcurrentLinkedQueue;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.concurrent.atomic.AtomicLong;
import java.util.concurrent.locks.LockSupport;
import org.smas.protocol.Channel;
import org.smas.protocol.GameState;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.ProtocolCodec;
import org.smas.protocol.ProtocolException;
import org.smas.protocol.RobotAction;
import org.smas.protocol.VisionFrame;
import org.smas.protocol.VisionSubscription;
import org.smas.transport.UdpTransport;

/**
 * The attacks on a restarted simulator, written from docs/PROTOCOL.md and docs/SECURITY.md (run by {@link LanTool}
 * in a namespace):
 * <ul>
 *   <li>{@code claims VISION SECONDS}: unauthenticated subscriptions naming all five robot ids, every 100 ms;
 *       prints {@code CLAIMS sent=N frames=F started=B} (B: a frame said the game runs);</li>
 *   <li>{@code capture-frames VISION FILE COUNT}: subscribes as a viewer and writes COUNT frames (signed for the
 *       session) to FILE;</li>
 *   <li>{@code replay-restart VISION ACTIONS ACTION_CAPTURE COUNT}: subscribes naming all five robots, and answers
 *       every frame of the (restarted) simulator with the signed actions captured in the first run under the same
 *       frame number, until COUNT are sent; prints {@code REPLAYED sent=N claims=M frames=F};</li>
 *   <li>{@code spoof-frames VISION FRAME_CAPTURE TARGETS PORT COUNT}: from local port PORT — which the test's
 *       nftables rule rewrites to the simulator's vision address and port, so that every datagram looks like the
 *       simulator's — COUNT unsigned frames with huge frame numbers, COUNT captured frames of the earlier session and
 *       COUNT frames of the current session sent again ten frames late, to every target; prints
 *       {@code SPOOFED unsigned=N old_session=N replayed=N}.</li>
 * </ul>
 */
final class RestartAttacks {
    /** Frame numbers of the forged frames start here: far ahead of any real one. */
    static final long HUGE = 1_000_000_000_000L;
    private static final ProtocolCodec CODEC = new ProtocolCodec();

    private RestartAttacks() {
    }

    private static void claimAll(UdpTransport udp, InetSocketAddress vision, AtomicLong tag, AtomicInteger sent) {
        for (int id = ObjectIds.WEST_FIRST; id <= ObjectIds.WEST_LAST; id++) {
            udp.send(new VisionSubscription(Channel.RCS, tag.incrementAndGet(), udp.localPort(), id, true), vision);
            sent.incrementAndGet();
        }
    }

    static void claims(InetSocketAddress vision, int seconds) throws Exception {
        AtomicInteger frames = new AtomicInteger();
        AtomicInteger running = new AtomicInteger();
        AtomicInteger sent = new AtomicInteger();
        AtomicLong tag = new AtomicLong();
        UdpTransport udp = UdpTransport.bind(null, 0, (m, sender) -> {
            if (m instanceof VisionFrame f) {
                frames.incrementAndGet();
                if (f.state() == GameState.RUNNING) {
                    running.incrementAndGet();
                }
            }
        });
        long end = System.nanoTime() + seconds * 1_000_000_000L;
        while (System.nanoTime() < end) {
            claimAll(udp, vision, tag, sent);
            LockSupport.parkNanos(100_000_000L);
        }
        udp.close();
        System.out.println("CLAIMS sent=" + sent.get() + " frames=" + frames.get() + " started=" + (running.get() > 0));
    }

    static void captureFrames(InetSocketAddress vision, Path file, int count) throws Exception {
        ConcurrentLinkedQueue<String> got = new ConcurrentLinkedQueue<>();
        AtomicInteger n = new AtomicInteger();
        UdpTransport udp = UdpTransport.bind(null, 0, (m, sender) -> {
            if (m instanceof VisionFrame f && f.auth() != null && n.incrementAndGet() <= count) {
                got.add(CODEC.encode(f));
            }
        });
        AtomicLong tag = new AtomicLong();
        while (n.get() < count) {
            udp.send(new VisionSubscription(Channel.COACH, tag.incrementAndGet(), udp.localPort(), 0, true), vision);
            LockSupport.parkNanos(200_000_000L);
        }
        udp.close();
        Files.write(file, got, StandardCharsets.US_ASCII);
        System.out.println("CAPTURED frames=" + got.size());
    }

    static void replayIntoRestart(InetSocketAddress vision, InetSocketAddress actions, Path actionCapture, int count)
            throws Exception {
        Map<Long, List<RobotAction>> byTag = new HashMap<>();
        for (String line : Files.readAllLines(actionCapture, StandardCharsets.US_ASCII)) {
            try {
                if (CODEC.decode(line) instanceof RobotAction a && a.auth() != null) {
                    byTag.computeIfAbsent(a.tag(), t -> new ArrayList<>()).add(a);
                }
            } catch (ProtocolException e) {
                // a half-written last line
            }
        }
        AtomicInteger sent = new AtomicInteger();
        AtomicInteger claims = new AtomicInteger();
        AtomicInteger frames = new AtomicInteger();
        UdpTransport out = UdpTransport.bind(null, 0, null);
        ArrayDeque<RobotAction> due = new ArrayDeque<>();
        Object lock = new Object();
        UdpTransport udp = UdpTransport.bind(null, 0, (m, sender) -> {
            if (m instanceof VisionFrame f) {
                frames.incrementAndGet();
                synchronized (lock) {
                    due.addAll(byTag.getOrDefault(f.tag(), List.of()));
                    lock.notifyAll();
                }
            }
        });
        AtomicLong tag = new AtomicLong();
        long nextClaim = 0;
        long end = System.nanoTime() + 60_000_000_000L;
        while (sent.get() < count && System.nanoTime() < end) {
            if (System.nanoTime() >= nextClaim) {
                claimAll(udp, vision, tag, claims);
                nextClaim = System.nanoTime() + 100_000_000L;
            }
            RobotAction a;
            synchronized (lock) {
                a = due.poll();
                if (a == null) {
                    lock.wait(20);
                    continue;
                }
            }
            out.send(a, actions); // the first run's signed answer to the frame with this number
            sent.incrementAndGet();
            LanTool.pace();
        }
        udp.close();
        out.close();
        System.out.println("REPLAYED sent=" + sent.get() + " claims=" + claims.get() + " frames=" + frames.get());
    }

    static void spoofFrames(InetSocketAddress vision, Path frameCapture, String targets, int port, int count)
            throws Exception {
        List<VisionFrame> old = new ArrayList<>();
        for (String line : Files.readAllLines(frameCapture, StandardCharsets.US_ASCII)) {
            if (CODEC.decode(line) instanceof VisionFrame f) {
                old.add(f);
            }
        }
        if (old.isEmpty()) {
            throw new IllegalStateException("no captured frames");
        }
        ArrayDeque<VisionFrame> recent = new ArrayDeque<>();
        UdpTransport viewer = UdpTransport.bind(null, 0, (m, sender) -> {
            if (m instanceof VisionFrame f && f.auth() != null) {
                synchronized (recent) {
                    recent.addLast(f);
                    while (recent.size() > 40) {
                        recent.removeFirst();
                    }
                }
            }
        });
        viewer.send(new VisionSubscription(Channel.COACH, 1, viewer.localPort(), 0, true), vision);
        // the spoofing socket: the test's SNAT rule gives its datagrams the simulator's vision address and port
        UdpTransport spoof = UdpTransport.bind(null, port, null);
        List<InetSocketAddress> to = new ArrayList<>();
        for (String t : targets.split(",")) {
            to.add(LanTool.endpoint(t));
        }
        long[] sent = new long[3];
        for (int i = 0; i < count; i++) {
            for (InetSocketAddress t : to) {
                spoof.send(LanTool.forgedFrame(HUGE + i), t);
                sent[0]++;
                LanTool.pace();
                spoof.send(old.get(i % old.size()), t);
                sent[1]++;
                LanTool.pace();
            }
            VisionFrame late;
            while (true) {
                synchronized (recent) {
                    late = recent.size() >= 20 ? recent.pollFirst() : null;
                }
                if (late != null) {
                    break;
                }
                if (i % 10 == 0) {
                    viewer.send(new VisionSubscription(Channel.COACH, 2 + i, viewer.localPort(), 0, true), vision);
                }
                LockSupport.parkNanos(5_000_000L);
            }
            for (InetSocketAddress t : to) {
                spoof.send(late, t); // a genuine frame of this session, ten frames and more after the real one
                sent[2]++;
                LanTool.pace();
            }
        }
        spoof.close();
        viewer.close();
        try (PrintWriter w = new PrintWriter(System.out, true)) {
            w.println("SPOOFED unsigned=" + sent[0] + " old_session=" + sent[1] + " replayed=" + sent[2]);
        }
    }
}
