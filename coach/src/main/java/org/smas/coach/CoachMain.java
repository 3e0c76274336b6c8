package org.smas.coach;

import java.util.Locale;
import java.util.concurrent.Callable;
import java.util.concurrent.CountDownLatch;
import org.smas.coach.formation.Formation;
import org.smas.coach.passes.PassPolicy;
import org.smas.coach.passes.PassRules;
import org.smas.coach.roles.GoalieSwap;
import org.smas.protocol.CoordinationMode;
import org.smas.protocol.Endpoint;
import org.smas.protocol.Side;
import org.smas.report.ReportJson;
import org.smas.transport.fault.FaultSpec;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.ParameterException;
import picocli.CommandLine.Spec;
import picocli.CommandLine;

/**
 * {@code smas coach}: runs the coaching system until interrupted, then prints its statistics.
 * Bad options fail before anything starts, with exit code 2.
 */
@Command(name = "smas coach", mixinStandardHelpOptions = true, version = "smas coach 0.1.0",
        description = {"The coaching system: gives control permits to the robot control systems,",
                "follows the vision frames and instructs the team (goalie swap, passes,",
                "role refresh). Prints its statistics on exit (Ctrl-C or SIGTERM).",
                "Robots on other machines need reachable endpoints: give the LAN address",
                "in --vision/--sim, or --advertise-host."},
        sortOptions = false)
public final class CoachMain implements Callable<Integer> {

    @Spec
    CommandSpec spec;

    @Option(names = "--port", paramLabel = "PORT",
            description = "permit server TCP port (default ${DEFAULT-VALUE}; 0 = any free)")
    int port = CoachConfig.DEFAULT_PORT;

    @Option(names = "--bind", paramLabel = "HOST",
            description = "address the permit server listens on (default ${DEFAULT-VALUE})")
    String bind = "127.0.0.1";

    @Option(names = "--vision", paramLabel = "HOST:PORT", converter = EndpointConverter.class,
            description = "the vision system (default ${DEFAULT-VALUE}); passed on in permits")
    Endpoint vision = CoachConfig.DEFAULT_VISION;

    @Option(names = "--sim", paramLabel = "HOST:PORT", converter = EndpointConverter.class,
            description = "where robots send their actions (default ${DEFAULT-VALUE}); passed on in permits")
    Endpoint sim = CoachConfig.DEFAULT_SIM;

    @Option(names = "--advertise-host", paramLabel = "HOST",
            description = "address given to robots instead of a loopback host in --vision/--sim")
    String advertiseHost;

    @Option(names = "--team", paramLabel = "west|east", converter = SideConverter.class,
            description = "team to coach (default west; east owns ids 11–15)")
    Side team = Side.WEST;

    @Option(names = "--mode", paramLabel = "synchronized|sequential", converter = ModeConverter.class,
            description = "coordination scheme (default synchronized)")
    CoordinationMode mode = CoordinationMode.SYNCHRONIZED;

    @Option(names = "--hysteresis", paramLabel = "RADII",
            description = "goalie-swap margin in robot radii (default ${DEFAULT-VALUE}; 0 = the design)")
    double hysteresis = GoalieSwap.DEFAULT_MARGIN_RADII;

    @Option(names = "--goalie-swap", paramLabel = "design|safe|off", converter = SwapRuleConverter.class,
            description = "design = swap as soon as a teammate is nearer our goal; safe = only while the ball is out "
                    + "of our defending zone (more than 0.87 from our goal line), when the goalie could not be back "
                    + "in goal before a kicked ball and the new goalie could; off = never (default safe)")
    GoalieSwap.Rule swapRule = GoalieSwap.Rule.DEFAULT;

    @Option(names = "--grace-ms", paramLabel = "MS",
            description = "how long a dropped robot's id is kept for its reconnect (default ${DEFAULT-VALUE})")
    long graceMs = CoachConfig.DEFAULT_GRACE_MILLIS;

    @Option(names = "--secret", paramLabel = "TEXT", description = "team secret (at least 8 characters): robots "
            + "win a permit by challenge-response, and the grant gives them a per-permit action key; only frames "
            + "signed for the simulator's session are taken; the secret never travels")
    String secret;

    @Option(names = "--secret-file", paramLabel = "FILE",
            description = "read the team secret from the first line of FILE")
    java.nio.file.Path secretFile;

    @Option(names = "--pass-timeout-frames", paramLabel = "N",
            description = "frames after which a planned pass is given up (default ${DEFAULT-VALUE})")
    int passTimeoutFrames = PassRules.DEFAULT_TIMEOUT_FRAMES;

    @Option(names = "--pass-cooldown-frames", paramLabel = "N",
            description = "frames after a pass before the next is planned (default ${DEFAULT-VALUE})")
    int passCooldownFrames = PassRules.DEFAULT_COOLDOWN_FRAMES;

    @Option(names = "--pass-policy", paramLabel = "design|smart|rated", converter = PassPolicyConverter.class,
            description = "design = every §4 pattern match is a pass; smart = only the worthwhile ones; rated = those "
                    + "the interception model expects to arrive, and open passes no opponent can contest "
                    + "(default rated)")
    PassPolicy passPolicy = PassPolicy.RATED;

    @Option(names = "--pass-margin", paramLabel = "SECONDS",
            description = "rated policy, §4 passes: seconds every opponent must lose to the ball at every point up to "
                    + "the catch, -1..2 (lower: more passes, more of them at risk; default ${DEFAULT-VALUE})")
    double passMargin = PassRules.DEFAULT_MARGIN_S;

    @Option(names = "--pass-line-up", paramLabel = "DEGREES",
            description = "rated policy, §4 passes: largest angle between the carrier's line to the ball and the pass, "
                    + "0..90 "
                    + "(higher: more passes, the carrier turns more before kicking; default ${DEFAULT-VALUE})")
    double passLineUp = PassRules.DEFAULT_LINE_UP_DEG;

    @Option(names = "--supporters", paramLabel = "N",
            description = "teammates sent to open spots while we have the ball, 0..3 (0 = no support play; default "
                    + "${DEFAULT-VALUE})")
    int supporters = CoachConfig.DEFAULT_SUPPORTERS;

    @Option(names = "--formation", paramLabel = "design|sweeper|forward|adaptive", converter = FormationConverter.class,
            description = "the standing roles: design = goalie, backup, offside, drive ball, center by player "
                    + "number; sweeper = the same with player 1 as sweeper, goal-side of the ball; forward = the "
                    + "sweeper formation with player 4 as forward, just ahead of the ball; adaptive = forward, and "
                    + "design while the opponents mark man to man (default adaptive)")
    Formation formation = Formation.DEFAULT;

    @Option(names = "--faults", paramLabel = "SPEC", converter = FaultSpecConverter.class,
            description = "inject faults into the instructions, e.g. loss=0.2,delay=5ms,jitter=3ms,dup=0.01,"
                    + "reorder=0.01 (default: none)")
    FaultSpec faults = FaultSpec.NONE;

    @Option(names = "--faults-seed", paramLabel = "N",
            description = "seed of the injected faults (default ${DEFAULT-VALUE})")
    long faultsSeed = 1;

    @Option(names = "--report", paramLabel = "FILE",
            description = "write the coach's report (counts and decision times) here as JSON when it stops")
    java.nio.file.Path report;

    @Option(names = "--idle-ms", paramLabel = "MS",
            description = "close a connection silent this long: no permit request, no heartbeat (default "
                    + "${DEFAULT-VALUE}; 0 = never)")
    long idleMs = CoachConfig.DEFAULT_IDLE_MILLIS;

    public static void main(String[] args) {
        System.exit(commandLine().execute(args));
    }

    static CommandLine commandLine() {
        CommandLine cl = new CommandLine(new CoachMain());
        cl.setParameterExceptionHandler((e, args) -> {
            e.getCommandLine().getErr().println("smas coach: " + e.getMessage());
            e.getCommandLine().getErr().println("Try 'smas coach --help' for the options.");
            return CommandLine.ExitCode.USAGE;
        });
        return cl;
    }

    /**
     * The configuration that these {@code smas coach} command-line words describe, as the coach process would
     * take them (the in-process match engine's coach).
     *
     * @throws IllegalArgumentException with a one-line reason for a bad option or value
     */
    public static CoachConfig configOf(java.util.List<String> args) {
        CoachMain m = new CoachMain();
        try {
            new CommandLine(m).parseArgs(args.toArray(String[]::new));
            return m.config();
        } catch (ParameterException e) {
            throw new IllegalArgumentException("coach: " + e.getMessage(), e);
        }
    }

    private String teamSecret() {
        org.smas.auth.TeamSecret s = org.smas.auth.TeamSecret.fromOptions(secret, secretFile);
        return s == null ? null : s.text();
    }

    /** The configuration the options describe; a bad combination is a usage error. */
    CoachConfig config() {
        try {
            return CoachConfig.builder().network(new CoachConfig.Network(bind, port, vision, sim, advertiseHost))
                    .side(team).mode(mode).permits(new CoachConfig.Permits(teamSecret(), graceMs, idleMs))
                    .passes(new PassRules(passPolicy, passMargin, passLineUp, passTimeoutFrames, passCooldownFrames))
                    .roles(new CoachConfig.Roles(formation, swapRule, hysteresis, supporters))
                    .faults(faults, faultsSeed).build();
        } catch (IllegalArgumentException e) {
            throw new ParameterException(spec.commandLine(), e.getMessage());
        }
    }

    @Override
    public Integer call() {
        CoachConfig config = config();
        // one thread serves the vision port and the permit connections, and decides on it
        org.smas.transport.EventLoops.shareOneLoop();
        Coach coach;
        try {
            coach = Coach.start(config);
        } catch (RuntimeException e) {
            System.err.println("smas coach: cannot start: " + e.getMessage());
            return 1;
        }
        CountDownLatch stopped = new CountDownLatch(1);
        Runtime.getRuntime().addShutdownHook(new Thread(() -> {
            coach.close();
            CoachStats stats = coach.stats();
            System.out.println(stats.summary());
            writeReport(stats);
            System.out.println(coach.inputSummary());
            System.out.flush();
            stopped.countDown();
        }, "coach-shutdown"));
        CoachConfig.Network net = config.network();
        System.out.println("coach listening on " + net.bindHost() + ":" + coach.port() + " for the "
                + config.side().name().toLowerCase(Locale.ROOT) + " team, " + config.mode().name()
                .toLowerCase(Locale.ROOT) + " mode; vision " + net.vision() + ", simulator " + net.sim());
        System.out.flush();
        try {
            stopped.await();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
        return 0;
    }

    private void writeReport(CoachStats stats) {
        if (report == null) {
            return;
        }
        try {
            ReportJson.write(report, stats.report());
        } catch (java.io.IOException e) {
            System.err.println("smas coach: cannot write the report " + report + ": " + e.getMessage());
        }
    }

    /** A converter that parses with a domain type's own {@code parse}: its message becomes picocli's. */
    abstract static class ParsingConverter<T> implements CommandLine.ITypeConverter<T> {
        private final java.util.function.Function<String, T> parse;

        ParsingConverter(java.util.function.Function<String, T> parse) {
            this.parse = parse;
        }

        @Override
        public T convert(String value) {
            try {
                return parse.apply(value);
            } catch (IllegalArgumentException e) {
                throw new CommandLine.TypeConversionException(e.getMessage());
            }
        }
    }

    static final class FaultSpecConverter extends ParsingConverter<FaultSpec> {
        FaultSpecConverter() {
            super(FaultSpec::parse);
        }
    }

    static final class SwapRuleConverter extends ParsingConverter<GoalieSwap.Rule> {
        SwapRuleConverter() {
            super(GoalieSwap.Rule::parse);
        }
    }

    static final class PassPolicyConverter extends ParsingConverter<PassPolicy> {
        PassPolicyConverter() {
            super(PassPolicy::parse);
        }
    }

    static final class FormationConverter extends ParsingConverter<Formation> {
        FormationConverter() {
            super(Formation::parse);
        }
    }

    static final class EndpointConverter extends ParsingConverter<Endpoint> {
        EndpointConverter() {
            super(Endpoint::parse);
        }
    }

    static final class SideConverter implements CommandLine.ITypeConverter<Side> {
        @Override
        public Side convert(String value) {
            return switch (value.toLowerCase(Locale.ROOT)) {
                case "west" -> Side.WEST;
                case "east" -> Side.EAST;
                default -> throw new CommandLine.TypeConversionException("expected west or east, got '" + value + "'");
            };
        }
    }

    static final class ModeConverter implements CommandLine.ITypeConverter<CoordinationMode> {
        @Override
        public CoordinationMode convert(String value) {
            return switch (value.toLowerCase(Locale.ROOT)) {
                case "synchronized", "sync" -> CoordinationMode.SYNCHRONIZED;
                case "sequential", "seq" -> CoordinationMode.SEQUENTIAL;
                default -> throw new CommandLine.TypeConversionException(
                        "expected synchronized or sequential, got '" + value + "'");
            };
        }
    }
}
