package org.smas.rcs;

import java.io.IOException;
import java.net.InetSocketAddress;
import java.time.Duration;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.Objects;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.atomic.AtomicInteger;

import org.slf4j.Logger;
import org.slf4j.LoggerFactory;
import org.smas.auth.ActionSigner;
import org.smas.auth.Session;
import org.smas.auth.TeamSecret;
import org.smas.protocol.Channel;
import org.smas.protocol.CoachInstruction;
import org.smas.protocol.DeclineReason;
import org.smas.protocol.Endpoint;
import org.smas.protocol.PermitDecline;
import org.smas.protocol.PermitGrant;
import org.smas.protocol.RobotAction;
import org.smas.rcs.behaviour.FuzzyRules;
import org.smas.transport.UdpOptions;
import org.smas.transport.EventLoops;
import org.smas.transport.UdpTransport;
import org.smas.transport.fault.FaultSpec;
import org.smas.vision.VisionClient;
import org.smas.vision.VisionClientOptions;

/**
 * A running robot control system (DESIGN.md §1, RCS side): gets a control permit from the coach, subscribes to
 * vision on a local UDP port, decides on every frame and sends the action to the simulator, until the match
 * ends. Startable in-process (tests run several in one JVM).
 */
final class RobotControl implements AutoCloseable {
    private static final Logger LOG = LoggerFactory.getLogger(RobotControl.class);
    /** Exit code when the coach refuses for good (bad secret, malformed request). */
    public static final int EXIT_REFUSED = 2;
    /** After this many "id held" declines the RCS takes any free id. */
    private static final int ID_HELD_RETRIES = 5;

    private final RcsConfig config;
    private final DecisionStats stats = new DecisionStats();
    /** Send-only socket for actions. */
    private final UdpTransport udp;
    private volatile VisionClient vision;
    private final DecisionLoop loop;
    /** Opens the vision socket off the event loop. */
    private final java.util.concurrent.ExecutorService setup = java.util.concurrent.Executors.newSingleThreadExecutor(
            r -> {
                Thread t = new Thread(r, "rcs-setup");
                t.setDaemon(true);
                return t;
            });
    private final CoachLink coach;
    private final CompletableFuture<Integer> finished = new CompletableFuture<>();
    private final AtomicInteger idHeldDeclines = new AtomicInteger();

    private volatile int robotId;
    private volatile InetSocketAddress visionAddress;
    private volatile InetSocketAddress simAddress;
    /** Signs the actions under the current permit's key (team secret), or {@code null}. */
    private volatile ActionSigner signer;
    /** Frames refused under the secret by the vision clients closed so far, by cause, in the clients' order. */
    private final Map<String, Long> authRefusedBefore = java.util.Collections.synchronizedMap(new LinkedHashMap<>());
    /** The simulator session the frames come from (team secret), or {@code null}. */
    private volatile Session session;
    private final TeamSecret secret;
    private final java.util.concurrent.atomic.LongAdder framesRefusedBefore = new java.util.concurrent.atomic.LongAdder();
    /** Receive vision frames from this multicast group instead of subscribing, or {@code null}. */
    private final VisionMulticast multicast;

    /** A multicast group to take the vision frames from ({@code --vision-multicast}, {@code --interface}). */
    public record VisionMulticast(java.net.InetAddress group, int port, java.net.NetworkInterface networkInterface) {
    }

    private RobotControl(RcsConfig config, FuzzyRules rules, VisionMulticast multicast) throws IOException {
        this.config = config;
        this.multicast = multicast;
        this.secret = config.secret() == null ? null : TeamSecret.of(config.secret());
        // decide where the sockets are served when the process shares one loop (RcsMain), else on a thread
        this.loop = new DecisionLoop(rules, this::sendAction, stats, config.answerTimeout(), id -> finish(0),
                "rcs-decide", EventLoops.sharedLoop());
        this.udp = UdpTransport.bind(config.bindHost(), 0, null, UdpOptions.defaults().withFaults(config.faults(),
                FaultSpec.streamSeed(config.faultsSeed(), "actions-" + config.name())));
        this.coach = new CoachLink(config, new Permits());
    }

    /** Starts an RCS: binds its UDP socket and begins connecting to the coach. */
    public static RobotControl start(RcsConfig config, FuzzyRules rules) throws IOException {
        return start(config, rules, null);
    }

    /** Starts an RCS that takes its vision frames from a multicast group ({@code null}: subscribes). */
    public static RobotControl start(RcsConfig config, FuzzyRules rules, VisionMulticast multicast) throws IOException {
        return start(config, rules, multicast, 0);
    }

    /**
     * Starts an RCS that asks for {@code robotId} first (0: any free robot) — a restarted RCS asking for its old
     * robot gets it back at once while the coach keeps it reserved for its host.
     */
    public static RobotControl start(RcsConfig config, FuzzyRules rules, VisionMulticast multicast, int robotId)
            throws IOException {
        return start(config, rules, multicast, robotId, null);
    }

    /**
     * Likewise, the robot played by a hosted team's brain ({@code --brain teambots:CLASS}) when {@code host} is
     * given: it hosts the team's robot of the permit's id.
     */
    public static RobotControl start(RcsConfig config, FuzzyRules rules, VisionMulticast multicast, int robotId,
                                     java.util.function.IntFunction<org.smas.rcs.hosted.HostedRobots> host)
            throws IOException {
        Objects.requireNonNull(config, "config");
        Objects.requireNonNull(rules, "rules");
        RobotControl rcs = new RobotControl(config, rules, multicast);
        if (host != null) {
            rcs.loop.hostBrain(host);
        }
        rcs.coach.wantId(robotId);
        rcs.coach.start();
        return rcs;
    }

    /** Completes with the process exit code: 0 when the match ended, {@link #EXIT_REFUSED} when refused. */
    public CompletableFuture<Integer> finished() {
        return finished;
    }

    public DecisionStats stats() {
        return stats;
    }

    /** The robot id of the permit, or 0 before the first grant. */
    public int robotId() {
        return robotId;
    }

    public boolean coachConnected() {
        return coach.connected();
    }

    /** The local UDP port vision frames come to, or −1 before the first permit. */
    public int visionPort() {
        VisionClient v = vision;
        return v == null ? -1 : v.localPort();
    }

    /** Datagrams on the vision port(s) dropped because they did not come from the vision endpoint. */
    public long framesRefused() {
        VisionClient v = vision;
        return framesRefusedBefore.sum() + (v == null ? 0 : v.droppedNotFromVision());
    }

    /**
     * Frames from the vision endpoint refused under the team secret, by cause ({@code unsigned}, {@code bad_mac},
     * {@code old_session}, {@code replayed}); all zero without a secret.
     */
    public Map<String, Long> framesRefusedByCause() {
        Map<String, Long> out;
        synchronized (authRefusedBefore) {
            out = new LinkedHashMap<>(authRefusedBefore);
        }
        VisionClient v = vision;
        if (v != null) {
            v.framesRefused().forEach((cause, n) -> out.merge(cause, n, Long::sum));
        }
        return out;
    }

    private void keepRefusals(VisionClient v) {
        v.framesRefused().forEach((cause, n) -> authRefusedBefore.merge(cause, n, Long::sum));
    }

    /** A short name for logs and the summary. */
    public String label() {
        return (config.name() != null ? config.name() : "rcs") + (robotId != 0 ? "#" + robotId : "");
    }

    private void sendAction(RobotAction action) {
        InetSocketAddress to = simAddress;
        if (to != null) {
            ActionSigner s = signer;
            if (s != null) {
                VisionClient v = vision;
                s.useSession(v == null ? null : v.session()); // the session of the frames, whoever saw it first
            }
            udp.send(s != null && s.robotId() == action.robotId() ? s.sign(action) : action, to);
        }
    }

    /**
     * A new simulator session (team secret): from its first frame on, actions are signed with this permit's key for
     * that session — at once, with no new exchange with the coach — and the old run's frame numbers are forgotten.
     */
    private void onSession(Session s) {
        session = s;
        ActionSigner a = signer;
        if (a != null) {
            a.useSession(s);
        }
        loop.onNewSession();
    }

    /** (Re)subscribes to vision from a fresh local port; the client keeps the subscription alive. */
    private synchronized void subscribe(InetSocketAddress to, int id) {
        VisionClient old = vision;
        vision = null;
        if (old != null) {
            old.close();
            framesRefusedBefore.add(old.droppedNotFromVision());
            keepRefusals(old);
        }
        try {
            VisionClientOptions options = VisionClientOptions.of(to, Channel.RCS, id)
                    .withBind(config.bindHost(), 0)
                    .withIntervals(config.resubscribeAfter(), config.resubscribeAfter().multipliedBy(3));
            if (multicast != null) {
                // frames from the group, and only those sent from the vision endpoint the permit named
                options = options.withBind(null, 0).withMulticast(multicast.group(), multicast.port(),
                        multicast.networkInterface());
            }
            if (secret != null) {
                options = options.withSecret(secret);
            }
            vision = VisionClient.start(options, loop::onFrame, this::onSession);
        } catch (IOException e) {
            LOG.error("{}: cannot open the vision port on {}: {}", label(), config.bindHost(), e.getMessage());
            finish(1);
        }
    }

    private void finish(int code) {
        finished.complete(code);
    }

    /** Where to reach a service the coach named: a wildcard host means "on the coach's machine". */
    private InetSocketAddress resolve(Endpoint e) {
        String host = e.host();
        if (host.equals("0.0.0.0") || host.equals("::") || host.equals("*")) {
            host = config.coach().host();
        }
        return new InetSocketAddress(host, e.port());
    }

    @Override
    public void close() {
        synchronized (this) {
            VisionClient v = vision;
            if (v != null) {
                v.close();
                framesRefusedBefore.add(v.droppedNotFromVision());
                keepRefusals(v);
            }
            vision = null;
        }
        coach.close();
        loop.stop();
        try {
            loop.join(Duration.ofSeconds(1));
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
        udp.close();
        setup.shutdownNow();
        finished.complete(0);
    }

    /** Reactions to the coach link. */
    private final class Permits implements CoachLink.Listener {
        @Override
        public void onGrant(PermitGrant grant) {
            boolean first = robotId == 0;
            boolean moved = robotId != 0 && robotId != grant.robotId();
            robotId = grant.robotId();
            idHeldDeclines.set(0);
            if (secret != null && grant.auth() != null) {
                signer = new ActionSigner(secret, grant.robotId(), grant.auth().epoch(), session);
            }
            InetSocketAddress vision = resolve(grant.vision());
            simAddress = resolve(grant.sim());
            boolean newVision = !vision.equals(visionAddress);
            visionAddress = vision;
            loop.onPermit(grant.robotId(), grant.mode());
            loop.onCoachConnected(true);
            if (first || moved) {
                LOG.info("{}: permit for robot {} ({} side, {} mode); vision {}, simulator {}", label(),
                        grant.robotId(), grant.side(), grant.mode(), vision, simAddress);
            } else {
                stats.reconnected();
                LOG.info("{}: coach reconnected, robot {} kept", label(), grant.robotId());
            }
            if (newVision || first || moved) {
                int id = grant.robotId();
                // opening a socket waits for the event loop, so never on it (the permit arrives there)
                setup.execute(() -> subscribe(vision, id));
            }
        }

        @Override
        public boolean onDecline(PermitDecline decline) {
            String why = decline.text() == null ? "" : " (" + decline.text() + ")";
            switch (decline.reason()) {
                case DeclineReason.BAD_SECRET, DeclineReason.MALFORMED -> {
                    LOG.error("{}: the coach refused the permit, reason {}{}; giving up", label(), decline.reason(), why);
                    finish(EXIT_REFUSED);
                    return false;
                }
                case DeclineReason.ID_HELD -> {
                    if (idHeldDeclines.incrementAndGet() >= ID_HELD_RETRIES) {
                        LOG.warn("{}: robot id still held elsewhere{}; asking for any free id", label(), why);
                        coach.wantId(0);
                    }
                    return true;
                }
                case DeclineReason.TEAM_FULL -> {
                    LOG.warn("{}: team full{}; retrying", label(), why);
                    return true;
                }
                default -> {
                    LOG.warn("{}: permit declined, reason {}{}; retrying", label(), decline.reason(), why);
                    return true;
                }
            }
        }

        @Override
        public void onInstruction(CoachInstruction instruction) {
            loop.onInstruction(instruction);
        }

        @Override
        public void onLost() {
            LOG.warn("{}: coach lost; playing on", label());
            loop.onCoachConnected(false);
        }
    }
}
