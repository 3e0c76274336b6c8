package org.smas.sim;

import java.io.IOException;
import java.time.Duration;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.function.BiFunction;
import java.util.function.Function;
import java.util.concurrent.atomic.AtomicBoolean;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;
import org.smas.auth.Session;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.ProtocolCodec;
import org.smas.protocol.Side;
import org.smas.sim.net.AuthenticatedIntake;
import org.smas.sim.play.MatchSetup;
import org.smas.sim.play.Roster;
import org.smas.sim.net.ControlGuard;
import org.smas.sim.net.FramePublisher;
import org.smas.sim.record.LogHeader;
import org.smas.sim.record.MatchRecorder;
import org.smas.report.FaultReport;
import org.smas.report.ReportJson;
import org.smas.sim.stats.SimReports;
import org.smas.sim.play.TeamKind;
import org.smas.sim.team.TeamRoster;
import org.smas.transport.TransportStats;
import org.smas.vision.Subscriber;
import org.smas.vision.VisionOptions;

/**
 * A simulator process put together from a {@link SimConfig}: the engine with its teams, the vision system, the
 * action port, the recorder and the summary. Closing it (or a SIGTERM) ends the match, completes the log and
 * writes the summary.
 */
public final class Simulator implements AutoCloseable {
    private static final Logger LOG = LoggerFactory.getLogger(Simulator.class);

    private final SimConfig config;
    private final MatchEngine engine;
    /** The ports of the match's first team (or its only one), and the east team's when two coached teams meet. */
    private final TeamPorts first;
    private final TeamPorts east;
    private final NetworkSettings network;
    /** Who plays each side, for the start-up line to name a team the simulator hosts. */
    private final Roster playing;
    private final AtomicBoolean closed = new AtomicBoolean();
    private boolean summaryWritten;

    private Simulator(SimConfig config, MatchEngine engine, TeamPorts first, TeamPorts east, NetworkSettings network,
                      Roster playing) {
        this.config = config;
        this.engine = engine;
        this.first = first;
        this.east = east;
        this.network = network;
        this.playing = playing;
    }

    /** Opens sockets and the log; the match does not run yet. No faults, permit holders guarded. */
    public static Simulator open(SimConfig config) throws IOException {
        return open(config, NetworkSettings.defaults());
    }

    /**
     * Opens sockets and the log with these network settings; the match does not run yet. With the east team's own
     * ports ({@link NetworkSettings#eastTeam()}) the first ports serve the west team only, the others the east team.
     */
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
        Roster playing = roster.apply(settings.setup(), TeamRoster.of(settings.setup(), config.game().fclDir()));
        MatchEngine engine = new MatchEngine(settings, playing);
        VisionOptions vo = VisionOptions.defaults().withBind(config.sockets().bind(), config.sockets().visionPort());
        if (config.extraTarget() != null) {
            vo = vo.withExtraTarget(config.extraTarget(), config.networkInterface());
        }
        // under a team secret every run is a session of its own: nothing signed for an earlier run verifies
        NetworkSettings.EastTeam split = network.eastTeam();
        Session session = network.secret() == null ? null : Session.fresh();
        // one coach: its copies go to its side's intake; two: each team's port feeds its own
        Side firstSide = split == null && config.game().west() != TeamKind.REMOTE ? Side.EAST : Side.WEST;
        TeamPorts first = TeamPorts.open(engine, vo, config.sockets().bind(), config.sockets().actionPort(),
                network.secret(), session, network, split == null ? null : Simulator::west,
                engine.instructions(firstSide), "");
        TeamPorts east = null;
        if (split != null) {
            try {
                east = TeamPorts.open(engine, VisionOptions.defaults().withBind(config.sockets().bind(),
                        split.visionPort()), config.sockets().bind(), split.actionPort(), split.secret(), session,
                        network, id -> !west(id), engine.instructions(Side.EAST), "east-");
            } catch (IOException | RuntimeException e) {
                first.close();
                throw e;
            }
            LOG.info("the east team has its own ports: vision UDP {}, actions UDP {}", east.vision().localAddress(),
                    east.actions().localAddress());
        }
        if (!network.faults().isNone()) {
            LOG.info("injecting faults {} (seed {}) into vision frames and robot actions", network.faults(),
                    network.faultsSeed());
        }
        if (network.secret() == null) {
            TeamPorts other = east;
            engine.intake().guardWith(new ControlGuard(() -> subscribers(first, other), network.controlHoldMs(),
                    NetworkSettings.SUBSCRIBER_LIVE_MS, System::nanoTime));
            LOG.info("robot actions are unauthenticated (no team secret): the permit holder is told by its "
                    + "address and port only; use --secret or --secret-file on a shared network");
        } else {
            LOG.info("robot actions must be signed under the team secret (per-permit keys of session {}, MAC and "
                    + "counter)", session);
        }
        engine.publishTo(east == null ? first.publisher() : FramePublisher.both(first.publisher(), east.publisher()));
        engine.tickOnLastAnswer(); // answers come on the action ports' event loops, never inside a tick
        if (config.outputs().record() != null) {
            LogHeader header = LogHeader.of(settings.setup(),
                    config.game().fclDir() == null ? null : config.game().fclDir().toAbsolutePath().toString(), version(),
                    playing);
            engine.recordTo(MatchRecorder.open(config.outputs().record(), new ProtocolCodec(), header));
        }
        return new Simulator(config, engine, first, east, network, playing);
    }

    private static boolean west(int robotId) {
        return ObjectIds.isRobot(robotId) && ObjectIds.sideOf(robotId) == Side.WEST;
    }

    /** Every team's vision subscribers, the first team's first (the guard takes the oldest per robot). */
    private static List<Subscriber> subscribers(TeamPorts first, TeamPorts east) {
        if (east == null) {
            return first.vision().subscribers();
        }
        List<Subscriber> all = new ArrayList<>(first.vision().subscribers());
        all.addAll(east.vision().subscribers());
        return all;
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

    /** The signed-action gate under a team secret, or {@code null} without one (the first team's ports). */
    public AuthenticatedIntake authGate() {
        return first.authGate();
    }

    public MatchEngine engine() {
        return engine;
    }

    public int visionPort() {
        return first.vision().localPort();
    }

    /** Counters of the action port (malformed and refused datagrams among them). */
    public TransportStats actionTraffic() {
        return first.actionTraffic();
    }

    public int actionPort() {
        return first.actions().localPort();
    }

    /** The east team's own vision and action ports when two coached teams meet, else {@code null}. */
    public int[] eastPorts() {
        return east == null ? null : new int[] {east.vision().localPort(), east.actions().localPort()};
    }

    /** Runs the match on the calling thread until it ends, then writes the summary. */
    public void runToEnd() {
        LOG.info(startLine(config.game(), playing::hostedTeam, first.vision().localAddress(),
                first.actions().localAddress()));
        engine.run();
        writeSummary();
    }

    /**
     * The line the simulator logs as the match starts: the teams (a side it hosts by the team's name, e.g.
     * {@code teambots:smasteams.FastBreak}, as the record's header names it, not as {@code remote}), length, seed,
     * clock and the first team's ports.
     *
     * @param hostedTeam the team the simulator hosts on a side, or {@code null} ({@link Roster#hostedTeam})
     */
    static String startLine(SimConfig.Game game, Function<Side, String> hostedTeam, Object visionAt, Object actionsAt) {
        return "match: " + team(game.west(), hostedTeam.apply(Side.WEST)) + " vs "
                + team(game.east(), hostedTeam.apply(Side.EAST)) + ", " + game.minutes() + " min, seed " + game.seed()
                + ", " + game.clock().label() + " clock; vision UDP " + visionAt + ", actions UDP " + actionsAt;
    }

    private static String team(TeamKind kind, String hostedOrNull) {
        return hostedOrNull != null ? hostedOrNull : kind.label();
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
        m.put("action_port", dropCounts(first.actionTraffic()));
        m.put("vision_port", dropCounts(first.vision().stats().transport()));
        if (east != null) {
            m.put("east_action_port", dropCounts(east.actionTraffic()));
            m.put("east_vision_port", dropCounts(east.vision().stats().transport()));
        }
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
        m.putAll(first.refusals());
        if (east != null) {
            m.put("east_team", east.refusals());
        }
        return m;
    }

    /** What the fault layer did, when on. */
    public FaultReport faults() {
        return new FaultReport(network.faults().toString(), network.faultsSeed(),
                east == null ? first.frameFaults() : first.frameFaults().plus(east.frameFaults()),
                east == null ? first.actionFaults() : first.actionFaults().plus(east.actionFaults()), null);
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
        first.close();
        if (east != null) {
            east.close();
        }
    }
}
