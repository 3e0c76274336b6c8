package org.smas.sim;

import java.io.IOException;
import java.time.Duration;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.function.BiFunction;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicReference;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;
import org.smas.auth.Session;
import org.smas.auth.SessionSigner;
import org.smas.protocol.InstructionCopy;
import org.smas.protocol.ProtocolCodec;
import org.smas.sim.net.AuthenticatedIntake;
import org.smas.sim.play.MatchSetup;
import org.smas.sim.play.Roster;
import org.smas.sim.net.ControlGuard;
import org.smas.sim.net.CopyGate;
import org.smas.sim.net.FaultyVisionPublisher;
import org.smas.sim.net.VisionPublisher;
import org.smas.sim.record.LogHeader;
import org.smas.sim.record.MatchRecorder;
import org.smas.report.FaultReport;
import org.smas.report.ReportJson;
import org.smas.sim.stats.SimReports;
import org.smas.sim.team.TeamRoster;
import org.smas.transport.MessageHandler;
import org.smas.transport.TransportStats;
import org.smas.transport.UdpTransport;
import org.smas.transport.fault.FaultInjector;
import org.smas.transport.fault.FaultSpec;
import org.smas.transport.fault.FaultStats;
import org.smas.transport.fault.FaultyMessageHandler;
import org.smas.transport.fault.FaultyUdpSender;
import org.smas.vision.VisionOptions;
import org.smas.vision.VisionSystem;

/**
 * A simulator process put together from a {@link SimConfig}: the engine with its teams, the vision system, the
 * action port, the recorder and the summary. Closing it (or a SIGTERM) ends the match, completes the log and
 * writes the summary.
 */
public final class Simulator implements AutoCloseable {
    private static final Logger LOG = LoggerFactory.getLogger(Simulator.class);
    /** Without a secret: silence after which another source may send the coach's copies (a restarted coach). */
    private static final long COACH_HOLD_MS = 2000;

    private final SimConfig config;
    private final MatchEngine engine;
    private final VisionSystem vision;
    private final UdpTransport actions;
    private final NetworkSettings network;
    private final FaultyVisionPublisher faultyPublisher;
    private final FaultInjector actionFaults;
    private final AtomicBoolean closed = new AtomicBoolean();
    /** Checks signed actions under a team secret, or {@code null}. */
    private final AuthenticatedIntake authGate;
    private boolean summaryWritten;

    private Simulator(SimConfig config, MatchEngine engine, VisionSystem vision, UdpTransport actions,
                      NetworkSettings network, FaultyVisionPublisher faultyPublisher,
                      FaultInjector actionFaults, AuthenticatedIntake authGate) {
        this.authGate = authGate;
        this.config = config;
        this.engine = engine;
        this.vision = vision;
        this.actions = actions;
        this.network = network;
        this.faultyPublisher = faultyPublisher;
        this.actionFaults = actionFaults;
    }

    /** Opens sockets and the log; the match does not run yet. No faults, permit holders guarded. */
    public static Simulator open(SimConfig config) throws IOException {
        return open(config, NetworkSettings.defaults());
    }

    /** Opens sockets and the log with these network settings; the match does not run yet. */
    public static Simulator open(SimConfig config, NetworkSettings network) throws IOException {
        return open(config, network, (setup, ours) -> ours);
    }

    /**
     * Likewise, with the roster {@code roster} makes of the simulator's own (e.g. hosted teams on some sides:
     * {@link org.smas.sim.team.HostedTeams#over}).
     */
    public static Simulator open(SimConfig config, NetworkSettings network,
                                 BiFunction<MatchSetup, Roster, Roster> roster) throws IOException {
        EngineSettings settings = config.engineSettings();
        MatchEngine engine = new MatchEngine(settings,
                roster.apply(settings.setup(), TeamRoster.of(settings.setup(), config.game().fclDir())));
        VisionOptions vo = VisionOptions.defaults().withBind(config.sockets().bind(), config.sockets().visionPort());
        if (config.extraTarget() != null) {
            vo = vo.withExtraTarget(config.extraTarget(), config.networkInterface());
        }
        // under a team secret every run is a session of its own: nothing signed for an earlier run verifies
        Session session = network.secret() == null ? null : Session.fresh();
        if (session != null) {
            vo = vo.withSessions(new SessionSigner(network.secret(), session));
        }
        VisionSystem vision = VisionSystem.start(vo);
        UdpTransport actions;
        FaultyVisionPublisher faultyPublisher = null;
        FaultInjector actionFaults = null;
        FaultSpec faults = network.faults();
        // the action port hands over to the fault layer, once it exists, without re-binding
        AuthenticatedIntake authGate = network.secret() == null ? null
                : new AuthenticatedIntake(engine.intake(), network.secret(), session);
        MessageHandler intake = authGate != null ? authGate : engine.intake();
        AtomicReference<MessageHandler> actionTarget = new AtomicReference<>(intake);
        // the coach's instruction copies share the action port; only the coach's are taken (CopyGate)
        engine.instructions().guardWith(new CopyGate(network.secret(), session, COACH_HOLD_MS, System::nanoTime));
        try {
            actions = UdpTransport.bind(config.sockets().bind(), config.sockets().actionPort(), (m, sender) -> {
                if (m instanceof InstructionCopy) {
                    engine.instructions().onMessage(m, sender);
                } else {
                    actionTarget.get().onMessage(m, sender);
                }
            });
            if (!faults.isNone()) {
                actionFaults = new FaultInjector(faults,
                        FaultSpec.streamSeed(network.faultsSeed(), FaultSpec.ACTIONS_STREAM), actions.executor());
                actionTarget.set(new FaultyMessageHandler(intake, actionFaults));
                // frames leave from the vision socket: subscribers take frames only from the vision endpoint
                faultyPublisher = new FaultyVisionPublisher(vision, FaultyUdpSender.over(vision.transport(), faults,
                        FaultSpec.streamSeed(network.faultsSeed(), FaultSpec.VISION_STREAM)));
                LOG.info("injecting faults {} (seed {}) into vision frames and robot actions", faults,
                        network.faultsSeed());
            }
        } catch (IOException | RuntimeException e) {
            vision.close();
            throw e;
        }
        if (authGate == null) {
            engine.intake().guardWith(new ControlGuard(vision::subscribers, network.controlHoldMs(),
                    NetworkSettings.SUBSCRIBER_LIVE_MS, System::nanoTime));
            LOG.info("robot actions are unauthenticated (no team secret): the permit holder is told by its "
                    + "address and port only; use --secret or --secret-file on a shared network");
        } else {
            LOG.info("robot actions must be signed under the team secret (per-permit keys of session {}, MAC and "
                    + "counter)", session);
        }
        engine.publishTo(faultyPublisher != null ? faultyPublisher : new VisionPublisher(vision));
        if (config.outputs().record() != null) {
            LogHeader header = new LogHeader(settings.setup(),
                    config.game().fclDir() == null ? null : config.game().fclDir().toAbsolutePath().toString(), version());
            engine.recordTo(MatchRecorder.open(config.outputs().record(), new ProtocolCodec(), header));
        }
        return new Simulator(config, engine, vision, actions, network, faultyPublisher, actionFaults, authGate);
    }

    /** The build's version (from a resource the build writes, so a jar and a class folder say the same). */
    public static String version() {
        try (var in = Simulator.class.getResourceAsStream("version.properties")) {
            if (in != null) {
                java.util.Properties p = new java.util.Properties();
                p.load(in);
                String v = p.getProperty("version");
                if (v != null && !v.isBlank() && !v.startsWith("${")) {
                    return v;
                }
            }
        } catch (IOException e) {
            // fall through
        }
        return "dev";
    }

    /** The signed-action gate under a team secret, or {@code null} without one. */
    public AuthenticatedIntake authGate() {
        return authGate;
    }

    public MatchEngine engine() {
        return engine;
    }

    public int visionPort() {
        return vision.localPort();
    }

    /** Counters of the action port (malformed and refused datagrams among them). */
    public TransportStats actionTraffic() {
        return actions.stats();
    }

    public int actionPort() {
        return actions.localPort();
    }

    /** Runs the match on the calling thread until it ends, then writes the summary. */
    public void runToEnd() {
        LOG.info("match: {} vs {}, {} min, seed {}, {} clock; vision UDP {}, actions UDP {}",
                config.game().west().label(), config.game().east().label(), config.game().minutes(), config.game().seed(), config.game().clock().label(),
                vision.localAddress(), actions.localAddress());
        engine.run();
        writeSummary();
    }

    private synchronized void writeSummary() {
        if (config.outputs().summary() == null || summaryWritten) {
            return;
        }
        summaryWritten = true;
        try {
            ReportJson.write(config.outputs().summary(), SimReports.of(engine).withProcessExtras(rejectedInput(), control(), faults()));
        } catch (IOException e) {
            LOG.error("cannot write the summary {}: {}", config.outputs().summary(), e.getMessage());
        }
    }

    /** Datagrams refused by the action and vision ports, by cause (each is also logged with its source). */
    public Map<String, Object> rejectedInput() {
        Map<String, Object> m = new LinkedHashMap<>();
        m.put("action_port", dropCounts(actions.stats()));
        m.put("vision_port", dropCounts(vision.stats().transport()));
        return m;
    }

    private static Map<String, Object> dropCounts(TransportStats t) {
        Map<String, Object> m = new LinkedHashMap<>();
        m.put("malformed", t.malformed());
        m.put("oversized", t.oversized());
        m.put("non_ascii", t.nonAscii());
        m.put("unknown_channel", t.unknownChannel());
        m.put("handler_errors", t.handlerErrors());
        return m;
    }

    /** Who was refused control of a robot. */
    public Map<String, Object> control() {
        Map<String, Object> m = new LinkedHashMap<>();
        ControlGuard g = engine.intake().guard();
        m.put("hold_ms", network.controlHoldMs());
        m.put("refused_not_subscriber", g == null ? 0 : g.refusedNotSubscriber());
        m.put("refused_held_by_other_source", g == null ? 0 : g.refusedHeldByOther());
        m.put("claims_refused", g == null ? 0 : g.claimsRefused());
        if (authGate != null) {
            m.put("authenticated", authGate.counters());
            // subscriptions not signed for this session: frames only, no robot, no start
            m.put("subscriptions_unauthenticated", vision.unauthenticatedSubscriptions());
            m.put("subscriptions_bad_auth", vision.badSubscriptions());
        }
        m.put("instruction_copies_refused", engine.instructions().gate().refusedCounts());
        return m;
    }

    /** What the fault layer did, when on. */
    public FaultReport faults() {
        return new FaultReport(network.faults().toString(), network.faultsSeed(),
                faultyPublisher == null ? FaultStats.ZERO : faultyPublisher.faultStats(),
                actionFaults == null ? FaultStats.ZERO : actionFaults.stats(), null);
    }

    /** Ends the match, waits for the log to complete, writes the summary (once), closes the sockets. */
    @Override
    public void close() {
        if (!closed.compareAndSet(false, true)) {
            return;
        }
        engine.end();
        try {
            engine.awaitEnd(Duration.ofSeconds(5));
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
        writeSummary();
        actions.close();
        vision.close();
    }
}
