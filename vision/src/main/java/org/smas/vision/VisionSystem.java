package org.smas.vision;

import java.io.IOException;
import java.net.InetSocketAddress;
import java.util.List;
import java.util.concurrent.atomic.LongAdder;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;
import org.smas.auth.SessionSigner;
import org.smas.protocol.Message;
import org.smas.protocol.ProtocolCodec;
import org.smas.protocol.VisionFrame;
import org.smas.protocol.VisionSubscription;
import org.smas.transport.MessageHandler;
import org.smas.transport.TransportStats;
import org.smas.transport.UdpOptions;
import org.smas.transport.UdpTransport;

/**
 * The vision system the simulator hosts: a UDP port where coach and RCSs subscribe
 * ({@code SUB port [robotId]}, the address taken from the datagram), and {@link #publish} sending each
 * frame — encoded once — to every subscriber, and optionally to a LAN broadcast or multicast address.
 * Thread-safe; publishing never blocks, and costs nothing but the count when nobody listens.
 */
public final class VisionSystem implements AutoCloseable {
    private static final Logger LOG = LoggerFactory.getLogger(VisionSystem.class);
    /** How often publishing looks for expired subscribers, at most. */
    private static final long EXPIRY_CHECK_NANOS = 1_000_000_000L;

    private final VisionOptions options;
    private final ProtocolCodec codec = new ProtocolCodec();
    private final SubscriberTable table;
    private final UdpTransport udp;
    private final LongAdder framesPublished = new LongAdder();
    private final LongAdder datagramsSent = new LongAdder();
    private final LongAdder sendFailures = new LongAdder();
    private final LongAdder ignored = new LongAdder();
    private volatile long lastExpiryCheck = System.nanoTime();

    private final long expiryCheckNanos;

    private VisionSystem(VisionOptions options) throws IOException {
        this.options = options;
        long timeout = options.subscriberTimeout().toNanos();
        this.expiryCheckNanos = timeout == 0 ? Long.MAX_VALUE : Math.min(EXPIRY_CHECK_NANOS, Math.max(1, timeout / 4));
        this.table = new SubscriberTable(options.subscriberTimeout(), options.maxSubscribers(), options.sessions());
        UdpOptions udpOptions = UdpOptions.defaults();
        if (options.extraTarget() != null) {
            udpOptions = options.extraTarget().getAddress().isMulticastAddress()
                    ? udpOptions.withNetworkInterface(options.networkInterface())
                    : udpOptions.withBroadcast(true);
        }
        this.udp = UdpTransport.bind(options.bindHost(), options.port(), this::onMessage, udpOptions);
    }

    /** Starts listening for subscriptions. */
    public static VisionSystem start(VisionOptions options) throws IOException {
        VisionSystem v = new VisionSystem(options);
        LOG.info("vision system listening on UDP {}{}{}", v.localAddress(),
                options.extraTarget() != null ? ", also sending to " + options.extraTarget() : "",
                options.sessions() != null ? ", frames signed for session " + options.sessions().session() : "");
        return v;
    }

    /**
     * Sends a frame to every subscriber (and the extra target). A frame whose send time is −1 gets the wall
     * clock stamped in when {@link VisionOptions#stampSendTime()} is on.
     */
    public void publish(VisionFrame frame) {
        framesPublished.increment();
        InetSocketAddress extra = options.extraTarget();
        if (table.targets().length == 0 && extra == null && !expiryDue()) {
            return;
        }
        VisionFrame f = frame;
        if (options.stampSendTime() && frame.sentMicros() < 0) {
            f = new VisionFrame(frame.tag(), frame.scoreWest(), frame.scoreEast(), frame.objects(), frame.tick(),
                    options.microsClock().getAsLong(), frame.state(), frame.lockstep());
        }
        sendToAll(f);
    }

    /** Sends any other message (e.g. a {@link org.smas.protocol.GameStateChange}) to every subscriber. */
    public void publishMessage(Message message) {
        sendToAll(message);
    }

    private synchronized void sendToAll(Message m) {
        if (expiryDue()) {
            lastExpiryCheck = System.nanoTime();
            int n = table.expire();
            if (n > 0) {
                LOG.info("forgot {} vision subscriber(s) that stopped renewing", n);
            }
        }
        InetSocketAddress[] targets = table.targets();
        InetSocketAddress extra = options.extraTarget();
        if (targets.length == 0 && extra == null) {
            return;
        }
        byte[] bytes = codec.encodeBytes(m);
        SessionSigner sessions = options.sessions();
        if (sessions != null && m instanceof VisionFrame) {
            bytes = sessions.sign(bytes); // one MAC per frame, the same bytes for every subscriber
        }
        // all subscribers in one hand-over to the socket's thread (the array is replaced, never changed)
        int queued = udp.sendEncodedToAll(bytes, targets);
        datagramsSent.add(queued);
        sendFailures.add(targets.length - queued);
        if (extra != null) {
            send(bytes, extra);
        }
    }

    private void send(byte[] bytes, InetSocketAddress to) {
        if (udp.sendEncoded(bytes, to)) {
            datagramsSent.increment();
        } else {
            sendFailures.increment();
        }
    }

    private boolean expiryDue() {
        return System.nanoTime() - lastExpiryCheck > expiryCheckNanos;
    }

    private void onMessage(Message m, InetSocketAddress sender) {
        if (m instanceof VisionSubscription s) {
            switch (table.apply(s, sender)) {
                case ADDED -> LOG.info("vision subscriber {}:{} (robot {}, channel {})", sender.getAddress()
                        .getHostAddress(), s.port(), s.robotId(), s.channel());
                case REMOVED -> LOG.info("vision subscriber {}:{} left", sender.getAddress().getHostAddress(),
                        s.port());
                case REFUSED -> LOG.warn("refused vision subscriber {}:{}: already {} subscribers",
                        sender.getAddress().getHostAddress(), s.port(), options.maxSubscribers());
                case UNAUTHENTICATED -> LOG.info("vision subscriber {}:{} naming robot {} is not signed for this "
                        + "session: frames only, until it subscribes signed", sender.getAddress().getHostAddress(),
                        s.port(), s.robotId());
                case BAD_AUTH -> LOG.warn("vision subscriber {}:{}: its AU does not verify for this session or "
                        + "repeats a counter: frames only", sender.getAddress().getHostAddress(), s.port());
                default -> { }
            }
            return;
        }
        MessageHandler other = options.otherMessages();
        if (other != null) {
            other.onMessage(m, sender);
        } else {
            ignored.increment();
        }
    }

    /** Subscriptions not signed for the session (team secret only): they got frames, nothing else. */
    public long unauthenticatedSubscriptions() {
        return table.unauthenticated.sum();
    }

    /** Subscriptions whose {@code AU} did not verify or repeated a counter (team secret only): ignored. */
    public long badSubscriptions() {
        return table.badAuth.sum();
    }

    /** Who gets frames now, oldest first. */
    public List<Subscriber> subscribers() {
        return table.snapshot();
    }

    public VisionStats stats() {
        TransportStats transport = udp.stats();
        return new VisionStats(framesPublished.sum(), datagramsSent.sum(), sendFailures.sum() + transport.sendFailures(),
                table.subscriptions.sum(), table.unsubscriptions.sum(), table.expired.sum(), table.refused.sum(),
                ignored.sum(), transport);
    }

    /**
     * The vision socket itself, for a sender that must send frames from the vision endpoint (subscribers take
     * frames only from the endpoint they subscribed to).
     */
    public UdpTransport transport() {
        return udp;
    }

    public InetSocketAddress localAddress() {
        return udp.localAddress();
    }

    public int localPort() {
        return udp.localPort();
    }

    @Override
    public void close() {
        udp.close();
    }
}
