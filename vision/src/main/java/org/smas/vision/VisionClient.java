package org.smas.vision;

import java.io.IOException;
import java.net.InetSocketAddress;
import java.util.EnumMap;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.concurrent.ScheduledFuture;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicLong;
import java.util.concurrent.atomic.LongAdder;
import java.util.function.Consumer;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;
import org.smas.auth.Session;
import org.smas.auth.SessionFollower;
import org.smas.protocol.Message;
import org.smas.protocol.VisionFrame;
import org.smas.protocol.VisionSubscription;
import org.smas.transport.DatagramHandler;
import org.smas.transport.DropLog;
import org.smas.transport.MessageHandler;
import org.smas.transport.TransportStats;
import org.smas.transport.UdpOptions;
import org.smas.transport.UdpTransport;

/**
 * A subscriber's side of the vision system: binds a UDP port, subscribes from it (so the vision system
 * learns the right address), re-sends the subscription every {@code retry} until frames arrive and every
 * {@code keepAlive} after that, and hands each frame to a consumer on the socket's thread. Frames older than
 * the newest one seen (by TAG) are still delivered; callers that must not go back in time compare tags.
 * With {@link VisionClientOptions#withMulticast} it joins the vision system's multicast group instead of
 * subscribing. Only datagrams from the vision endpoint ({@link VisionClientOptions#vision()}, when known — always
 * when subscribing) are taken; anything else is dropped, counted ({@link #droppedNotFromVision()}) and logged at
 * most once per sender every 10 s.
 */
public final class VisionClient implements AutoCloseable {
    private static final Logger LOG = LoggerFactory.getLogger(VisionClient.class);

    private final VisionClientOptions options;
    private final Consumer<VisionFrame> frames;
    private final UdpTransport udp;
    private final AtomicLong nextTag = new AtomicLong(1);
    private final LongAdder framesReceived = new LongAdder();
    private final LongAdder subscriptionsSent = new LongAdder();
    private final LongAdder notFromVision = new LongAdder();
    private final DropLog dropLog = new DropLog(LOG, 10_000_000_000L);
    private volatile VisionFrame latest;
    private volatile long lastFrameNanos;
    private volatile long lastSubscribeNanos;
    private final ScheduledFuture<?> renewal;
    /** Under a team secret: checks the frames, follows the simulator's session, signs the subscriptions. */
    private final SessionFollower follower;
    private final Consumer<Session> onSession;
    private final Map<SessionFollower.Verdict, LongAdder> refused = new EnumMap<>(SessionFollower.Verdict.class);
    private final DropLog authLog = new DropLog(LOG, 10_000_000_000L);

    private VisionClient(VisionClientOptions options, Consumer<VisionFrame> frames, Consumer<Session> onSession)
            throws IOException {
        this.options = options;
        this.frames = frames;
        this.onSession = onSession;
        this.follower = options.secret() == null ? null : new SessionFollower(options.secret());
        for (SessionFollower.Verdict v : SessionFollower.Verdict.values()) {
            refused.put(v, new LongAdder());
        }
        UdpOptions udpOptions = UdpOptions.defaults();
        if (options.multicastGroup() != null) {
            udpOptions = udpOptions.withMulticast(options.multicastGroup(), options.networkInterface());
        }
        this.udp = UdpTransport.bind(options.bindHost(), options.bindPort(), new Datagrams(), udpOptions);
        if (options.multicastGroup() == null) {
            subscribe(true, false);
            long checkMs = Math.max(1, options.retry().toMillis() / RENEW_CHECKS_PER_RETRY);
            this.renewal = udp.executor().scheduleAtFixedRate(this::renew, checkMs, checkMs, TimeUnit.MILLISECONDS);
        } else {
            this.renewal = null;
        }
    }

    /** Binds, subscribes and keeps the subscription alive until {@link #close()}. */
    public static VisionClient start(VisionClientOptions options, Consumer<VisionFrame> frames) throws IOException {
        return new VisionClient(options, frames, s -> { });
    }

    /**
     * As {@link #start(VisionClientOptions, Consumer)}; under a team secret {@code onSession} hears, on the socket
     * thread and before that frame is handed on, of each new simulator session (the first, and a restarted
     * simulator's) from its first genuine frame.
     */
    public static VisionClient start(VisionClientOptions options, Consumer<VisionFrame> frames,
                                     Consumer<Session> onSession) throws IOException {
        return new VisionClient(options, frames, onSession);
    }

    /**
     * Runs {@value #RENEW_CHECKS_PER_RETRY} times per retry interval: while no frame came for half a retry interval
     * (before the first, or the simulator stopped) it subscribes at every check, so that a restarted simulator is
     * subscribed to within a quarter of the retry interval; while frames flow it renews every keep-alive interval.
     */
    private void renew() {
        long now = System.nanoTime();
        boolean flowing = lastFrameNanos != 0 && now - lastFrameNanos < options.retry().toNanos() / 2;
        if (!flowing || now - lastSubscribeNanos >= options.keepAlive().toNanos() - options.retry().toNanos() / 2) {
            subscribe(true, flowing);
        }
    }

    private static final int RENEW_CHECKS_PER_RETRY = 4;

    /**
     * @param signed under a team secret, sign it for the session followed; unsigned while no frames come (before
     *               the first, or the simulator restarted: its session may be gone), so that a new simulator still
     *               sends frames, whose first one makes this client subscribe again, signed
     */
    private void subscribe(boolean on, boolean signed) {
        lastSubscribeNanos = System.nanoTime();
        subscriptionsSent.increment();
        VisionSubscription s = new VisionSubscription(options.channel(), nextTag.getAndIncrement(), udp.localPort(),
                options.robotId(), on);
        udp.send(follower == null || !signed ? s : follower.sign(s), options.vision());
    }

    /** The socket's handler: frames come with their bytes, over which their MAC is checked as they arrived. */
    private final class Datagrams implements DatagramHandler {
        @Override
        public void onDatagram(Message message, InetSocketAddress sender, byte[] text, int length) {
            received(message, sender, text, length);
        }

        @Override
        public void onMessage(Message message, InetSocketAddress sender) {
            received(message, sender, null, 0);
        }
    }

    private void received(Message m, InetSocketAddress sender, byte[] text, int length) {
        InetSocketAddress source = options.vision();
        if (source != null && !fromVision(source, sender)) {
            notFromVision.increment();
            dropLog.warn(sender, "dropped " + (m instanceof VisionFrame ? "frame" : "datagram"),
                    () -> "not from the vision endpoint " + source + " this client subscribed to");
            return;
        }
        if (follower != null && !authentic(m, sender, text, length)) {
            return;
        }
        if (m instanceof VisionFrame f) {
            if (lastFrameNanos == 0) {
                LOG.info("vision frames arriving from {} on port {}", sender, udp.localPort());
            }
            lastFrameNanos = System.nanoTime();
            latest = f;
            framesReceived.increment();
            frames.accept(f);
            return;
        }
        MessageHandler other = options.otherMessages();
        if (other != null) {
            other.onMessage(m, sender);
        }
    }

    /**
     * Under a team secret: whether a datagram is a frame signed for the simulator's latest session; anything else is
     * dropped, frames counted by cause and logged at most once per sender every 10 s (other messages — game state
     * changes, which frames repeat — are not signed and are ignored). A new session is subscribed to at once, signed.
     * The MAC is checked over the datagram's bytes ({@code text}, valid during the call), not the frame encoded again.
     */
    private boolean authentic(Message m, InetSocketAddress sender, byte[] text, int length) {
        if (!(m instanceof VisionFrame f)) {
            return false;
        }
        SessionFollower.Verdict v = follower.verify(f, text, length);
        if (v == SessionFollower.Verdict.NEW_SESSION) {
            Session s = follower.session();
            onSession.accept(s);
            // a frame may come while the socket is being bound; with multicast there is no subscription
            if (options.multicastGroup() == null && udp != null) {
                LOG.info("simulator session {} from {}: subscribing for it", s, sender);
                subscribe(true, true);
            } else {
                LOG.info("simulator session {} from {}", s, sender);
            }
        } else if (v == SessionFollower.Verdict.REPLAYED) {
            // counted, not logged: the network duplicates and reorders datagrams too
            refused.get(v).increment();
        } else if (!v.accepted()) {
            refused.get(v).increment();
            authLog.warn(sender, "dropped frame " + f.tag(), () -> switch (v) {
                case UNSIGNED -> "not signed (no FA piece; this client has the team secret)";
                case BAD_MAC -> "bad MAC (forged, altered or under another secret)";
                case OLD_SESSION -> "from an earlier simulator session than " + follower.session();
                default -> "frame number not above the last one taken (a replay or a duplicate)";
            });
        }
        return v.accepted();
    }

    /**
     * Frames dropped under a team secret, by cause ({@code unsigned}, {@code bad_mac}, {@code old_session},
     * {@code replayed}); all zero without a secret.
     */
    public Map<String, Long> framesRefused() {
        Map<String, Long> out = new LinkedHashMap<>();
        for (SessionFollower.Verdict v : SessionFollower.Verdict.values()) {
            if (!v.accepted()) {
                out.put(v.name().toLowerCase(java.util.Locale.ROOT), refused.get(v).sum());
            }
        }
        return out;
    }

    /** The simulator session followed (team secret), or {@code null}. */
    public Session session() {
        return follower == null ? null : follower.session();
    }

    /** Whether {@code sender} is the vision endpoint (same address and port). */
    private static boolean fromVision(InetSocketAddress vision, InetSocketAddress sender) {
        if (sender == null || sender.getPort() != vision.getPort()) {
            return false;
        }
        if (vision.getAddress() == null || sender.getAddress() == null) {
            return vision.getHostString().equals(sender.getHostString());
        }
        return vision.getAddress().equals(sender.getAddress());
    }

    /**
     * Datagrams dropped because they did not come from the vision endpoint this client subscribed to (forged or
     * stray frames); each sender is logged at most once every 10 s.
     */
    public long droppedNotFromVision() {
        return notFromVision.sum();
    }

    /** The UDP port frames arrive on. */
    public int localPort() {
        return udp.localPort();
    }

    /** The newest frame received, or {@code null}. */
    public VisionFrame latest() {
        return latest;
    }

    public long framesReceived() {
        return framesReceived.sum();
    }

    public long subscriptionsSent() {
        return subscriptionsSent.sum();
    }

    public TransportStats stats() {
        return udp.stats();
    }

    /** Unsubscribes (best effort) and closes the socket. */
    @Override
    public void close() {
        if (renewal != null) {
            renewal.cancel(false);
            if (udp.isOpen()) {
                subscribe(false, true);
            }
        }
        udp.close();
    }
}
