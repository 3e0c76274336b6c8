package org.smas.coach;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.net.InetSocketAddress;
import java.time.Duration;
import java.time.Instant;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ArrayBlockingQueue;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.Executors;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicLong;
import java.util.concurrent.atomic.LongAdder;
import java.util.function.IntPredicate;
import org.HdrHistogram.Histogram;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;
import org.smas.auth.TeamSecret;
import org.smas.coach.decisions.Decision;
import org.smas.coach.decisions.DecisionCycle;
import org.smas.coach.decisions.DecisionTimer;
import org.smas.coach.decisions.FrameDecider;
import org.smas.coach.instructions.Broadcaster;
import org.smas.coach.instructions.InstructionCopies;
import org.smas.coach.permits.ControlPermit;
import org.smas.coach.permits.PermitDesk;
import org.smas.coach.permits.PermitRegistry;
import org.smas.coach.permits.PermitView;
import org.smas.protocol.Channel;
import org.smas.protocol.CoachInstruction;
import org.smas.protocol.VisionFrame;
import org.smas.transport.EventLoops;
import org.smas.transport.TcpOptions;
import org.smas.transport.TcpServerTransport;
import org.smas.transport.TransportStats;
import org.smas.transport.fault.FaultInjector;
import org.smas.transport.fault.FaultSpec;
import org.smas.transport.fault.FaultStats;
import org.smas.vision.VisionClient;
import org.smas.vision.VisionClientOptions;

/**
 * A running coaching system (DESIGN.md §1): the permit server on TCP, the subscription to the vision system, and
 * the decision thread that turns each vision frame into instructions. Started by {@code smas coach} and by
 * the control panel's Coach button alike.
 *
 * <p>Threads: transport threads answer permit requests and hand frames over; one decision thread owns the
 * {@link DecisionCycle}. Frames wait in a small queue; when the decision thread falls behind the oldest
 * frame is dropped (and counted), so decisions always work on fresh data. Instructions go out through
 * {@link Broadcaster}, which never blocks.
 *
 * <p>What is sent per frame: in lockstep (the frame says so) every frame is answered to every permitted
 * robot, with an empty instruction if there is nothing to say, so robots can wait for it; in sequential mode
 * every permitted robot is instructed on every frame; otherwise (synchronized, real time) only decisions
 * are sent. Every instruction carries the tag of the frame it answers.
 */
public final class Coach implements AutoCloseable {

    private static final Logger LOG = LoggerFactory.getLogger(Coach.class);
    private static final int FRAME_QUEUE = 64;
    /** The coach writes a heartbeat after this much silence on a robot's connection. */
    private static final Duration HEARTBEAT = Duration.ofSeconds(1);

    private final CoachConfig config;
    private final AtomicLong tags = new AtomicLong();
    private final PermitRegistry registry;
    private final Broadcaster broadcaster;
    private final DecisionCycle cycle;
    private final FrameDecider decider;
    private final DecisionTimer timer = new DecisionTimer();
    private final BlockingQueue<VisionFrame> frames = new ArrayBlockingQueue<>(FRAME_QUEUE);
    private final LongAdder framesDropped = new LongAdder();
    private final IntPredicate permitted;
    private final AtomicBoolean closed = new AtomicBoolean();
    private final Thread decisionThread;
    /** Decide on the shared event loop instead of the decision thread. */
    private final boolean inline;
    private final ScheduledExecutorService housekeeping;
    private final TcpServerTransport server;
    private final VisionClient vision;
    private final FaultInjector instructionFaults;
    private final InstructionCopies copies;

    private Coach(CoachConfig config) throws IOException {
        this.config = config;
        CoachConfig.Network net = config.network();
        String secret = config.permits().secret();
        this.registry = new PermitRegistry(config.side(), secret, config.permits().graceMillis(),
                System::currentTimeMillis);
        this.broadcaster = new Broadcaster(config.side());
        this.cycle = new DecisionCycle(config);
        this.permitted = registry::isLive;
        this.decider = new FrameDecider(cycle, config.mode(), tags::incrementAndGet, permitted);
        PermitDesk desk = new PermitDesk(config, registry, broadcaster, tags::incrementAndGet,
                System::currentTimeMillis, cycle::welcome);
        this.inline = EventLoops.sharedLoop() != null;
        this.decisionThread = new Thread(this::decideLoop, "coach-decisions");
        this.decisionThread.setDaemon(true);
        this.housekeeping = Executors.newSingleThreadScheduledExecutor(r -> {
            Thread t = new Thread(r, "coach-permits");
            t.setDaemon(true);
            return t;
        });
        TcpServerTransport tcp = null;
        InstructionCopies copyOut = null;
        TeamSecret teamSecret = secret == null ? null : TeamSecret.of(secret);
        try {
            copyOut = InstructionCopies.open(net.sim(), teamSecret, System.currentTimeMillis());
            this.copies = copyOut;
            try {
                tcp = TcpServerTransport.start(net.bindHost(), net.port(), desk,
                        TcpOptions.defaults().withHeartbeat(HEARTBEAT, Channel.COACH)
                                .withIdleTimeout(Duration.ofMillis(config.permits().idleMillis())));
            } catch (IOException e) {
                throw new IOException("permit server on " + net.bindHost() + ":" + net.port() + ": "
                        + e.getMessage(), e);
            }
            this.server = tcp;
            InetSocketAddress visionAddress = new InetSocketAddress(net.vision().host(), net.vision().port());
            if (visionAddress.isUnresolved()) {
                throw new IOException("vision host " + net.vision().host() + " cannot be resolved");
            }
            // with the process's one shared loop (CoachMain) a frame is decided on the thread that read it, and
            // the instructions are written on that same thread; else the decision thread takes frames in turn
            VisionClientOptions visionOptions = VisionClientOptions.of(visionAddress, Channel.COACH, 0);
            if (teamSecret != null) {
                visionOptions = visionOptions.withSecret(teamSecret);
            }
            // a restarted simulator (new session) gets copies signed for it from its first frame on
            this.vision = VisionClient.start(visionOptions, inline ? this::decideSafely : this::enqueue,
                    copyOut::useSession);
        } catch (IOException | RuntimeException e) {
            if (tcp != null) {
                tcp.close();
            }
            if (copyOut != null) {
                copyOut.close();
            }
            housekeeping.shutdownNow();
            throw e;
        }
        CoachConfig.Faults faults = config.faults();
        if (!faults.spec().isNone()) {
            instructionFaults = new FaultInjector(faults.spec(), FaultSpec.streamSeed(faults.seed(),
                    FaultSpec.INSTRUCTIONS_STREAM), housekeeping);
            broadcaster.injectFaults(instructionFaults);
            LOG.info("injecting faults {} (seed {}) into instructions", faults.spec(), faults.seed());
        } else {
            instructionFaults = null;
        }
        if (!inline) {
            decisionThread.start();
        }
        // frees lapsed reservations on time (and logs it) even when nobody asks for a permit
        housekeeping.scheduleWithFixedDelay(registry::expire, 250, 250, TimeUnit.MILLISECONDS);
        LOG.info("coach for the {} team ({} mode) listening on {}:{}; vision {}, simulator {}",
                config.side(), config.mode(), net.bindHost(), server.localPort(), net.vision(), net.sim());
    }

    /**
     * Starts a coach: permit server, vision subscription, decision thread.
     *
     * @throws UncheckedIOException when a socket cannot be opened (e.g. the port is taken)
     */
    public static Coach start(CoachConfig config) {
        try {
            return new Coach(config);
        } catch (IOException e) {
            throw new UncheckedIOException(e.getMessage(), e);
        }
    }

    /** Called on the vision socket's thread: never blocks. */
    private void enqueue(VisionFrame frame) {
        while (!frames.offer(frame)) {
            if (frames.poll() != null) {
                framesDropped.increment();
            }
        }
    }

    private void decideLoop() {
        while (!closed.get()) {
            VisionFrame frame;
            try {
                frame = frames.take();
            } catch (InterruptedException e) {
                return;
            }
            decideSafely(frame);
        }
    }

    private void decideSafely(VisionFrame frame) {
        try {
            decide(frame);
        } catch (RuntimeException e) {
            LOG.error("frame {} not decided", frame.tag(), e);
        }
    }

    private void decide(VisionFrame frame) {
        long t0 = System.nanoTime();
        long reorderedBefore = decider.reordered();
        CoachInstruction answer = decider.answer(frame);
        if (decider.reordered() != reorderedBefore) {
            framesDropped.increment();
            return;
        }
        if (answer != null) {
            // the copy first: on one host it then reaches the simulator before any robot's answer to it
            copies.send(answer);
            broadcaster.broadcast(answer);
        }
        timer.record(System.nanoTime() - t0);
        Decision d = decider.lastDecision();
        if (d.swap() != null && LOG.isDebugEnabled()) {
            LOG.debug("frame {}: robot {} is goalie now, robot {} takes {}", frame.tag(), d.swap().newGoalie(),
                    d.swap().oldGoalie(), org.smas.protocol.Strategy.name(d.swap().oldGoalieRole()));
        }
        if (d.pass() != null && LOG.isDebugEnabled()) {
            LOG.debug("frame {}: pass {} → {}", frame.tag(), d.pass().passer(), d.pass().receiver());
        }
    }

    /** The permit server's TCP port (useful with port 0). */
    public int port() {
        return server.localPort();
    }

    /** The UDP port vision frames arrive on. */
    public int visionPort() {
        return vision.localPort();
    }

    public CoachConfig config() {
        return config;
    }

    /** A snapshot of the permits and reservations, in robot id order. */
    public List<PermitView> permits() {
        List<ControlPermit> held = registry.snapshot();
        List<PermitView> out = new ArrayList<>(held.size());
        for (ControlPermit p : held) {
            int id = p.robotId();
            out.add(new PermitView(id, p.connected(), p.remoteAddress(), p.name(), cycle.currentStrategy(id),
                    broadcaster.sent(id), Instant.ofEpochMilli(broadcaster.lastSeenMillis(id))));
        }
        return out;
    }

    /** Permits on live connections. */
    public int permitsHeld() {
        return registry.held();
    }

    public CoachStats stats() {
        Histogram h = timer.snapshot();
        boolean any = h.getTotalCount() > 0;
        return new CoachStats(registry.held(), registry.granted(), registry.declined(), cycle.frames(),
                framesDropped.sum(), cycle.swaps(), cycle.passesPlanned(), broadcaster.totalSent(),
                broadcaster.totalDropped(), any ? h.getMean() / 1000 : 0,
                any ? h.getValueAtPercentile(50) / 1000.0 : 0, any ? h.getValueAtPercentile(99) / 1000.0 : 0,
                any ? h.getMaxValue() / 1000.0 : 0, cycle.passEnds());
    }

    /** Counters of the permit server's connections (refused lines by cause, idle connections closed). */
    public TransportStats permitTraffic() {
        return server.stats();
    }

    /** What the instruction fault layer did ({@link FaultStats#ZERO} without {@code --faults}). */
    public FaultStats instructionFaults() {
        return instructionFaults == null ? FaultStats.ZERO : instructionFaults.stats();
    }

    /** One line about refused input and injected faults, printed on exit after {@link CoachStats#summary()}. */
    public String inputSummary() {
        TransportStats t = server.stats();
        FaultStats f = instructionFaults();
        return String.format(java.util.Locale.ROOT,
                "coach: refused input %d malformed, %d oversized, %d non-ASCII, %d unknown-channel lines; %d idle "
                        + "connections closed; permits declined %d; faults %s: %d lost, %d duplicated, %d delayed, "
                        + "%d reordered; frames refused (not from the vision endpoint) %d; under the secret %s",
                t.malformed(), t.oversized(), t.nonAscii(), t.unknownChannel(), t.idleClosed(), registry.declined(),
                config.faults().spec(), f.lost(), f.duplicated(), f.delayed(), f.reordered(), vision.droppedNotFromVision(),
                vision.framesRefused());
    }

    /** Stops everything; safe to call more than once. */
    @Override
    public void close() {
        if (!closed.compareAndSet(false, true)) {
            return;
        }
        vision.close();
        server.close();
        copies.close();
        housekeeping.shutdownNow();
        decisionThread.interrupt();
        try {
            decisionThread.join(1000);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
        LOG.info("coach stopped");
    }
}
