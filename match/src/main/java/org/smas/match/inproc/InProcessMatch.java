package org.smas.match.inproc;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.net.InetSocketAddress;
import java.nio.file.Files;
import java.time.Duration;
import java.util.EnumMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.atomic.AtomicLong;
import java.util.function.IntPredicate;
import java.util.function.Consumer;
import java.util.function.UnaryOperator;
import org.HdrHistogram.Histogram;
import org.smas.coach.CoachConfig;
import org.smas.coach.CoachMain;
import org.smas.coach.CoachStats;
import org.smas.coach.decisions.DecisionCycle;
import org.smas.coach.decisions.FrameDecider;
import org.smas.match.launch.MatchCommands;
import org.smas.match.launch.MatchConfig;
import org.smas.match.launch.MatchFailure;
import org.smas.match.launch.MatchPorts;
import org.smas.match.launch.MatchResult;
import org.smas.match.summary.JsonFiles;
import org.smas.match.summary.MatchReport;
import org.smas.report.CoachReport;
import org.smas.report.FaultReport;
import org.smas.report.MatchStatus;
import org.smas.report.SimReport;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.Side;
import org.smas.rcs.DecisionStats;
import org.smas.rcs.RobotDecider;
import org.smas.rcs.behaviour.FuzzyRules;
import org.smas.sim.ClockMode;
import org.smas.sim.EngineSettings;
import org.smas.sim.MatchEngine;
import org.smas.sim.SimConfig;
import org.smas.sim.SimMain;
import org.smas.sim.Simulator;
import org.smas.sim.net.FramePublisher;
import org.smas.sim.play.Roster;
import org.smas.sim.record.LogHeader;
import org.smas.sim.record.MatchRecorder;
import org.smas.sim.stats.SimReports;
import org.smas.sim.stats.StatusFeed;
import org.smas.sim.team.HostedTeams;
import org.smas.sim.team.TeamRoster;
import org.smas.protocol.ProtocolCodec;

/**
 * A whole lockstep match in this JVM and on the calling thread: the simulator's {@link MatchEngine}, the
 * coach's {@link FrameDecider} and, for a coached team (either side), five {@link RobotDecider}s, wired by
 * {@link InMemoryLinks} (every message through the protocol codec, no sockets). Each part is configured from
 * the very command-line words {@link MatchCommands} gives the processes, so both deployments play the same
 * match: the same seed and options write the same match log, byte for byte.
 *
 * <p>Under {@code --faults} (loss and dup only: {@link LinkFaults}) the links lose and duplicate the streams
 * the processes fault, with the same per-stream seeds, in a fixed order (the coach, then the robots by id), so
 * the same seed and faults seed write the same log. The processes draw in arrival order, which timing decides,
 * so their logs under faults are not reproducible and differ from this one; the meaning is the same: a missing
 * answer ends the simulator's wait (here at once) and the robot keeps its previous command.
 *
 * <p>Thread-safe: every call builds its own parts, so matches can run side by side on a pool.
 */
public final class InProcessMatch {
    /** A dummy endpoint: nothing is sent to it, the intake only counts by it. */
    private static final MatchPorts NO_PORTS = new MatchPorts(1, 2, 3);

    private InProcessMatch() {
    }

    /** Refuses, with a one-line reason, what this engine cannot play, a hosted team that does not load too. */
    public static void check(MatchConfig config) {
        checkSetup(config).hosted().check();
    }

    /**
     * Refuses what {@link #check} refuses but a hosted team that does not load (for a caller that has loaded its
     * teams once for many matches); returns the simulator's options.
     */
    public static SimMain.Parsed checkSetup(MatchConfig config) {
        if (config.game().clock() != ClockMode.LOCKSTEP) {
            throw new IllegalArgumentException("the inproc engine plays lockstep matches only (--clock lockstep); "
                    + "use --engine processes for real time");
        }
        SimMain.Parsed sim = checkOptions(config);
        LinkFaults.check(sim.network().faults());
        return sim;
    }

    /** Refuses simulator and coach options their processes would refuse (any engine); returns the simulator's. */
    public static SimMain.Parsed checkOptions(MatchConfig config) {
        MatchCommands commands = new MatchCommands(null, config, NO_PORTS);
        SimMain.Parsed sim = SimMain.configOf(commands.simArgs(config.outputs().logDir().resolve("sim-summary.json")));
        for (Side side : config.coachedSides()) {
            CoachMain.configOf(commands.coachArgs(side));
        }
        return sim;
    }

    /** Plays the match to its end; writes the log and summary the configuration names. */
    public static MatchResult play(MatchConfig requested) throws MatchFailure, IOException {
        return play(requested, null);
    }

    /** Likewise, handing the match's status to {@code status} every second of wall time (null: nobody). */
    public static MatchResult play(MatchConfig requested, Consumer<MatchStatus> status)
            throws MatchFailure, IOException {
        Session session = Session.open(requested, UnaryOperator.identity());
        if (status != null) {
            StatusFeed.attach(session.engine(), Duration.ofSeconds(1), status);
        }
        session.run();
        return session.result();
    }

    /**
     * One in-process match, set up and not yet played: a caller may arrange the world first (a test scenario),
     * listen to the engine, and end it early.
     */
    public static final class Session {
        private final MatchConfig config;
        private final MatchEngine engine;
        /** The coached teams, west first (none, one or two). */
        private final List<Team> teams;
        private final LinkFaults faults;
        /** The sides played by teams written outside SMAS, hosted as the simulator process hosts them. */
        private final HostedTeams hosted;
        private final long t0 = System.nanoTime();
        private double wall;
        private double cpuSeconds;

        private Session(MatchConfig config, MatchEngine engine, List<Team> teams, LinkFaults faults,
                        HostedTeams hosted) {
            this.config = config;
            this.engine = engine;
            this.teams = teams;
            this.faults = faults;
            this.hosted = hosted;
        }

        /**
         * Sets the match up as the processes would from {@code requested}.
         *
         * @param roster changes the simulator's roster (e.g. freezes robots for a scenario); identity for a match
         */
        public static Session open(MatchConfig requested, UnaryOperator<Roster> roster)
                throws MatchFailure, IOException {
            MatchConfig config = requested.with(b -> b.headless(true));
            try {
                check(config);
            } catch (IllegalArgumentException e) {
                throw new MatchFailure("inproc", e.getMessage());
            }
            Files.createDirectories(config.outputs().logDir());
            MatchCommands commands = new MatchCommands(null, config, NO_PORTS);
            SimMain.Parsed sim = SimMain.configOf(commands.simArgs(config.outputs().logDir().resolve("sim-summary.json")));
            SimConfig simConfig = sim.config();
            // every answer is in when a frame's publish returns, or was lost: waiting would only cost wall time
            EngineSettings settings = simConfig.engineSettings().withoutLockstepWait();
            LinkFaults faults = LinkFaults.of(sim.network().faults(), sim.network().faultsSeed());
            Roster ours = TeamRoster.of(settings.setup(), simConfig.game().fclDir());
            HostedTeams hosted = sim.hosted();
            Roster playing;
            try {
                playing = hosted.over(settings.setup(), ours);
            } catch (IllegalArgumentException | UncheckedIOException e) {
                throw new MatchFailure("inproc", e.getMessage());
            }
            MatchEngine engine = new MatchEngine(settings, roster.apply(playing));
            if (sim.series() != null) {
                engine.playSeries(sim.series());
            }
            List<Team> teams = new java.util.ArrayList<>();
            FramePublisher frames = null;
            for (Side side : config.coachedSides()) {
                Team team = Team.coached(config, commands, side);
                team.links.injectFaults(faults);
                team.links.connectSimulator(engine.intake());
                // each coach's copies go to its side's intake, as each team's coach sends them to its own port
                team.links.copyInstructionsTo(engine.instructions(side));
                frames = frames == null ? team.links : FramePublisher.both(frames, team.links);
                teams.add(team);
            }
            if (frames != null) {
                engine.publishTo(frames);
            }
            if (simConfig.outputs().record() != null) {
                LogHeader header = LogHeader.of(settings.setup(),
                        simConfig.game().fclDir() == null ? null : simConfig.game().fclDir().toAbsolutePath().toString(),
                        Simulator.version(), playing);
                engine.recordTo(MatchRecorder.open(simConfig.outputs().record(), new ProtocolCodec(), header));
            }
            return new Session(config, engine, List.copyOf(teams), faults, hosted);
        }

        public MatchEngine engine() {
            return engine;
        }

        /** Plays on the calling thread until the match ends (or {@link MatchEngine#end()} is called). */
        public void run() throws MatchFailure {
            var cpu = java.lang.management.ManagementFactory.getThreadMXBean();
            long cpu0 = cpu.getCurrentThreadCpuTime();
            try {
                engine.run();
            } catch (RuntimeException e) {
                throw new MatchFailure("inproc", "the match stopped at tick " + engine.match().tick() + ": " + e);
            } finally {
                wall = (System.nanoTime() - t0) / 1e9;
                cpuSeconds = (cpu.getCurrentThreadCpuTime() - cpu0) / 1e9;
            }
        }

        /** The summary ({@code smas match --summary} format), written where the configuration says. */
        public MatchResult result() throws IOException {
            try {
                hosted.finish(); // the teams' end-of-trial calls; their console lines are then in the log folder
            } catch (UncheckedIOException e) {
                throw e.getCause();
            }
            SimReport sim = SimReports.of(engine).withProcessExtras(null, null, faultsSummary());
            // with two coached teams the summary has the west coach's report (as the processes engine's)
            Map<Side, CoachReport> coaches = new EnumMap<>(Side.class);
            for (Team t : teams) {
                coaches.put(t.side, t.stats().report());
            }
            // CPU time of the one thread that played: the speed on one core, whatever else the machine is doing
            MatchReport report = MatchReport.ofCoaches(config, sim, coaches, wall).playedInProcess(cpuSeconds);
            if (config.outputs().summary() != null) {
                JsonFiles.write(config.outputs().summary(), report.toJson());
            }
            return new MatchResult(report, List.of(), config.outputs().logDir(), wall);
        }

        /** As the simulator's summary has it, with the coach's instructions, which the processes only log. */
        private FaultReport faultsSummary() {
            return new FaultReport(faults.spec().toString(), faults.seed(), faults.frames(), faults.actions(),
                    faults.instructions());
        }
    }

    /** The coached team: the coach and five robots, as the coach and RCS processes would set them up. */
    private static final class Team {
        final InMemoryLinks links;
        final DecisionCycle cycle;
        final FrameDecider decider;
        final Histogram decisionNanos = new Histogram(3_600_000_000_000L, 2);
        final DecisionStats[] robotStats = new DecisionStats[MatchConfig.ROBOTS];
        final Side side;

        private Team(CoachConfig coachConfig) {
            cycle = new DecisionCycle(coachConfig);
            side = coachConfig.side();
            IntPredicate ours = id -> ObjectIds.isRobot(id) && ObjectIds.sideOf(id) == side;
            AtomicLong tags = new AtomicLong();
            decider = new FrameDecider(cycle, coachConfig.mode(), tags::incrementAndGet, ours);
            links = new InMemoryLinks(frame -> {
                long s = System.nanoTime();
                var answer = decider.answer(frame);
                decisionNanos.recordValue(Math.max(0, System.nanoTime() - s));
                return answer;
            });
        }

        static Team coached(MatchConfig config, MatchCommands commands, Side side) {
            CoachConfig coachConfig = CoachMain.configOf(commands.coachArgs(side));
            Team t = new Team(coachConfig);
            FuzzyRules rules = config.game().fclDir() == null ? FuzzyRules.bundled() : FuzzyRules.fromDirectory(config.game().fclDir());
            long answerTimeout = Duration.ofMillis(config.waits().answerTimeoutMs() == null
                    ? MatchConfig.DETERMINISTIC_ANSWER_TIMEOUT_MS : config.waits().answerTimeoutMs()).toNanos();
            int first = coachConfig.side() == Side.WEST ? ObjectIds.WEST_FIRST : ObjectIds.EAST_FIRST;
            for (int i = 0; i < MatchConfig.ROBOTS; i++) {
                int robotId = first + i; // the permit desk hands out the free ids in order
                t.robotStats[i] = new DecisionStats();
                RobotDecider robot = new RobotDecider(rules,
                        t.links.actionsFrom(InetSocketAddress.createUnresolved(
                                commands.processName(side, "rcs-" + (i + 1)), 1)), t.robotStats[i],
                        answerTimeout, id -> { }, System::nanoTime);
                robot.onPermit(robotId, coachConfig.mode());
                robot.onCoachConnected(true);
                t.cycle.welcome(robotId);
                t.links.addRobot(robot);
            }
            return t;
        }

        CoachStats stats() {
            boolean any = decisionNanos.getTotalCount() > 0;
            return new CoachStats(MatchConfig.ROBOTS, MatchConfig.ROBOTS, 0, cycle.frames(), decider.reordered(),
                    cycle.swaps(), cycle.passesPlanned(), links.instructionsSent(), 0,
                    any ? decisionNanos.getMean() / 1000 : 0, any ? decisionNanos.getValueAtPercentile(50) / 1000.0 : 0,
                    any ? decisionNanos.getValueAtPercentile(99) / 1000.0 : 0,
                    any ? decisionNanos.getMaxValue() / 1000.0 : 0, cycle.passEnds());
        }
    }
}
