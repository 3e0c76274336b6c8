package org.smas.sim;

import java.nio.file.Path;
import java.util.Optional;
import java.util.concurrent.Callable;
import java.util.function.Supplier;
import org.smas.auth.SecretSource;
import org.smas.auth.TeamSecret;
import org.smas.protocol.Endpoint;
import org.smas.sim.play.MatchSetup;
import org.smas.sim.play.TeamKind;
import org.smas.sim.series.SituationFile;
import org.smas.sim.series.SituationSeries;
import org.smas.rcs.hosted.TeamHost;
import org.smas.sim.team.HostedTeams;
import org.smas.transport.fault.FaultSpec;
import org.smas.vision.VisionOptions;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import org.smas.report.MatchStatus;
import org.smas.report.ReportJson;
import org.smas.sim.stats.StatusFeed;
import java.time.Duration;

/**
 * {@code smas sim}: the simulator, its built-in teams and the vision system, headless (the {@code ui} module
 * opens its control panel through {@link MatchWindow}).
 */
@Command(name = "smas sim", mixinStandardHelpOptions = true, versionProvider = SimMain.Version.class,
        description = "TeamBots-style soccer simulator: plays a match, broadcasts vision frames over UDP, takes "
                + "robot actions over UDP, records and summarises.",
        footer = {"", "Control panel (smas-ui.jar, which scripts/smas sim runs; without --headless): press Coach, "
                + "start five RCS processes (smas rcs --coach HOST:40000 --secret-file PATH, the key file the panel shows), "
                + "press Start when all are connected. "
                + "Keys: C Coach, S Start, P Pause/Resume, E End, T trails, F1 help."})
public final class SimMain implements Callable<Integer> {

    @Option(names = "--headless", description = "no control panel; the match starts by itself once the remote "
            + "robots have subscribed to vision (in real time once they have also answered a second of waiting "
            + "frames, at most 5 s)")
    boolean headless;

    @Option(names = "--seed", defaultValue = "1", description = "seed of the ball noise (default ${DEFAULT-VALUE})")
    long seed;

    @Option(names = "--minutes", defaultValue = "60", description = "match length (default ${DEFAULT-VALUE})")
    double minutes;

    @Option(names = "--tick-ms", defaultValue = "25", description = "fixed step in ms (default ${DEFAULT-VALUE})")
    int tickMs;

    @Option(names = "--clock", defaultValue = "realtime", paramLabel = "realtime|lockstep",
            description = "realtime: a tick every tick length; lockstep: a tick as soon as every remote robot "
                    + "answered (default ${DEFAULT-VALUE})")
    String clock;

    @Option(names = "--west", defaultValue = "remote", paramLabel = "remote|coached|baseline|dmod|teambots:CLASS",
            description = "who plays west: remote (or coached: robots commanded over the network, e.g. a coach and "
                    + "five RCSs; either side may be), baseline, dmod, or teambots:CLASS (a TeamBots team from "
                    + "--team-path, played inside the simulator and recorded as remote) (default ${DEFAULT-VALUE})")
    String west;

    @Option(names = "--east", defaultValue = "dmod", paramLabel = "remote|coached|baseline|dmod|teambots:CLASS",
            description = "who plays east, likewise (default ${DEFAULT-VALUE})")
    String east;

    @Option(names = "--team-path", paramLabel = "PATH[:PATH...]",
            description = "folders and jars a teambots:CLASS side loads its classes from")
    String teamPath;

    @Option(names = "--team-console", paramLabel = "FILE",
            description = "write the console output (System.out and System.err) of the teambots:CLASS sides to FILE, "
                    + "each line prefixed with the side (default: this simulator's log)")
    Path teamConsole;

    @Option(names = "--bind", defaultValue = "127.0.0.1", description = "address of the UDP ports (default ${DEFAULT-VALUE})")
    String bind;

    @Option(names = "--vision-port", defaultValue = "" + VisionOptions.DEFAULT_PORT,
            description = "UDP port for vision subscriptions (default ${DEFAULT-VALUE})")
    int visionPort;

    @Option(names = "--action-port", defaultValue = "40002", description = "UDP port for robot actions (default ${DEFAULT-VALUE})")
    int actionPort;

    @Option(names = "--broadcast", paramLabel = "HOST:PORT", description = "also send every frame to this LAN broadcast address")
    String broadcast;

    @Option(names = "--multicast", paramLabel = "GROUP:PORT", description = "also send every frame to this multicast group")
    String multicast;

    @Option(names = "--interface", paramLabel = "NAME", description = "network interface for --multicast/--broadcast")
    String interfaceName;

    @Option(names = "--record", paramLabel = "FILE",
            description = "write the match log here (a name ending in .gz compresses it; replay with smas replay)")
    Path record;

    @Option(names = "--summary", paramLabel = "FILE", description = "write the JSON summary here at the end")
    Path summary;

    @Option(names = "--status", paramLabel = "FILE", description = "keep the match's status (clock, score, "
            + "passes) here as JSON, rewritten every second of wall time (smas match shows it)")
    Path status;

    @Option(names = "--scenarios", paramLabel = "FILE",
            description = "play the arranged situations of FILE one after another instead of a match, each until "
                    + "its pass ends, its kick window passes without one, or --minutes (JSON; see "
                    + "docs/PASSES.md); the summary lists how each ended")
    Path scenarios;

    @Option(names = "--failsafe-ms", defaultValue = "250",
            description = "a remote robot without actions for longer stops (default ${DEFAULT-VALUE})")
    long failsafeMs;

    @Option(names = "--lockstep-timeout-ms", defaultValue = "100",
            description = "lockstep: longest wait for the remote robots' answers (and the coach's instruction "
                    + "copy, once it sent one) (default ${DEFAULT-VALUE})")
    long lockstepTimeoutMs;

    @Option(names = "--fcl-dir", paramLabel = "DIR", description = "fuzzy rule files of the built-in teams (default: bundled)")
    Path fclDir;

    @Option(names = "--start-when", paramLabel = "N", defaultValue = "-1",
            description = "start by itself once N remote robots subscribed to vision (headless default: all "
                    + "remote robots; with the control panel only when given, else the Start button starts it)")
    int startWhen;

    @Option(names = "--faults", paramLabel = "SPEC",
            description = "inject network faults into vision frames out and robot actions in, e.g. "
                    + "loss=0.2,delay=5ms,jitter=3ms,dup=0.01,reorder=0.01 (default: none)")
    String faults;

    @Option(names = "--faults-seed", defaultValue = "1", description = "seed of the injected faults (default ${DEFAULT-VALUE})")
    long faultsSeed;

    @Option(names = "--control-hold-ms", defaultValue = "" + NetworkSettings.DEFAULT_CONTROL_HOLD_MS,
            description = "a robot takes actions only from the source that commanded it last, until that source "
                    + "has been silent this long (default ${DEFAULT-VALUE})")
    long controlHoldMs;

    @Option(names = "--secret", paramLabel = "TEXT",
            description = "team secret (at least 8 characters): sign every frame for this run's session and take only "
                    + "actions signed under a robot's current permit for it (give the same secret to the coach and the "
                    + "robots; written to a key file only you can read)")
    String secret;

    @Option(names = "--secret-file", paramLabel = "FILE", description = "read the team secret from the first line of FILE")
    Path secretFile;

    @Option(names = "--no-secret", description = "play unauthenticated (lab use). Default: headless, "
            + "unauthenticated; with the control panel a fresh random secret for this match in a key file only you "
            + "can read (mode 600, its path shown in the panel), which the Coach button's coach uses and robots "
            + "take with smas rcs --secret-file PATH")
    boolean noSecret;

    @Option(names = "--east-vision-port", paramLabel = "PORT",
            description = "two coached teams: the east team's own UDP port for vision subscriptions (with "
                    + "--east-action-port; the first ports then serve the west team only). Two coaches need them: "
                    + "one action port takes one coach's instruction copies")
    Integer eastVisionPort;

    @Option(names = "--east-action-port", paramLabel = "PORT",
            description = "two coached teams: the east team's own UDP port for its robots' actions and its coach's "
                    + "instruction copies")
    Integer eastActionPort;

    @Option(names = "--east-secret", paramLabel = "TEXT",
            description = "two coached teams: the east team's secret (its frames, actions and copies; --secret is "
                    + "then the west team's)")
    String eastSecret;

    @Option(names = "--east-secret-file", paramLabel = "FILE", description = "read the east team's secret from FILE")
    Path eastSecretFile;

    private final Supplier<Optional<MatchWindow>> windows;

    /** The headless simulator: without {@code --headless} it says where the panel is and runs headless. */
    public SimMain() {
        this(() -> {
            System.err.println("smas sim: no control panel here (it is in smas-ui.jar); running headless");
            return Optional.empty();
        });
    }

    /**
     * With the window opened without {@code --headless}; empty, after saying why on stderr, when none can open
     * here (the match then runs headless).
     */
    public SimMain(Supplier<Optional<MatchWindow>> windows) {
        this.windows = windows;
    }

    public static void main(String[] args) {
        System.exit(new CommandLine(new SimMain()).execute(args));
    }

    @Override
    public Integer call() throws Exception {
        SimConfig config;
        NetworkSettings network;
        SituationSeries series;
        SecretSource secretChoice;
        NetworkSettings.EastTeam eastPorts;
        HostedTeams hosted;
        try {
            config = config();
            series = series();
            network = new NetworkSettings(FaultSpec.parse(faults), faultsSeed, controlHoldMs);
            eastPorts = eastTeam(config);
            secretChoice = SecretSource.fromOptions(secret, secretFile, noSecret, null);
            hosted = hostedTeams();
            hosted.check();
        } catch (IllegalArgumentException e) {
            System.err.println("smas sim: " + e.getMessage());
            return 2;
        }
        MatchWindow window = null;
        if (!config.headless()) {
            window = windows.get().orElse(null);
            if (window == null) {
                config = withHeadless(config);
            }
        }
        // the session's secret is fixed at start: the panel's Coach button can only use what is made here
        // (two coached teams get their secrets from the launcher: one of their own each)
        SecretSource secretSource = secretChoice != null ? secretChoice
                : window != null && eastPorts == null ? SecretSource.fresh() : SecretSource.none();
        Path keyFile;
        try {
            keyFile = secretSource.resolveTemporary("smas-sim-");
            network = new NetworkSettings(network.faults(), network.faultsSeed(), network.controlHoldMs(),
                    keyFile == null ? null : TeamSecret.fromFile(keyFile), eastPorts);
        } catch (IllegalArgumentException | java.io.IOException e) {
            System.err.println("smas sim: team secret: " + e.getMessage());
            return 2;
        }
        if (secretChoice == null && keyFile != null) {
            System.err.println("smas sim: a fresh team secret for this match is in " + keyFile + " (mode 600); "
                    + "start the robots with smas rcs --secret-file " + keyFile);
        }
        if (config.game().clock() == ClockMode.LOCKSTEP) {
            // one thread for every socket: the last answer's thread plays the tick and sends its frame itself
            org.smas.transport.EventLoops.shareOneLoop();
        }
        Simulator sim;
        try {
            sim = Simulator.open(config, network, hosted::over);
        } catch (java.io.IOException e) {
            System.err.println("smas sim: cannot open ports or files: " + e.getMessage());
            return 2;
        } catch (RuntimeException e) {
            // e.g. unreadable fuzzy rule files
            System.err.println("smas sim: cannot set up the match: " + e.getMessage());
            return 2;
        }
        if (series != null) {
            sim.engine().playSeries(series);
        }
        if (status != null) {
            StatusFeed.attach(sim.engine(), Duration.ofSeconds(1), this::writeStatus);
        }
        Runtime.getRuntime().addShutdownHook(new Thread(sim::close, "smas-sim-shutdown"));
        if (window != null) {
            window.open(sim, config, keyFile);
        }
        sim.runToEnd();
        hosted.finish();
        var s = sim.engine().snapshot();
        System.out.println("final score " + s.score().west() + "-" + s.score().east() + " after " + s.time().tick() + " ticks");
        sim.close();
        if (window != null) {
            window.awaitClosed(); // the window shows the match summary until the user closes it
        }
        return 0;
    }

    private void writeStatus(MatchStatus s) {
        try {
            ReportJson.write(status, s);
        } catch (java.io.IOException e) {
            System.err.println("smas sim: cannot write the status " + status + ": " + e.getMessage());
        }
    }

    /**
     * The configuration and network settings that these {@code smas sim} command-line words describe, as the
     * simulator process would take them (the in-process match engine's simulator).
     *
     * @throws IllegalArgumentException with a one-line reason for a bad option or value
     */
    public static Parsed configOf(java.util.List<String> args) {
        SimMain m = new SimMain();
        try {
            new CommandLine(m).parseArgs(args.toArray(String[]::new));
        } catch (CommandLine.ParameterException e) {
            throw new IllegalArgumentException("sim: " + e.getMessage(), e);
        }
        SimConfig config = m.config();
        m.eastTeam(config); // the ports' checks; the secrets are the processes' own
        return new Parsed(config, new NetworkSettings(FaultSpec.parse(m.faults), m.faultsSeed, m.controlHoldMs),
                m.series(), m.hostedTeams());
    }

    /** The sides played by teams written outside SMAS ({@code teambots:CLASS}), not yet loaded. */
    private HostedTeams hostedTeams() {
        return HostedTeams.of(west, east, teamPath, teamConsole);
    }

    /** The east team's own ports and secret, or {@code null} when it has none (one set of ports). */
    private NetworkSettings.EastTeam eastTeam(SimConfig config) {
        if (eastVisionPort == null && eastActionPort == null) {
            if (eastSecret != null || eastSecretFile != null) {
                throw new IllegalArgumentException("--east-secret and --east-secret-file need the east team's own "
                        + "ports (--east-vision-port, --east-action-port)");
            }
            return null;
        }
        if (eastVisionPort == null || eastActionPort == null) {
            throw new IllegalArgumentException("give the east team both its ports: --east-vision-port and "
                    + "--east-action-port");
        }
        if (config.game().west() != TeamKind.REMOTE || config.game().east() != TeamKind.REMOTE) {
            throw new IllegalArgumentException("the east team's own ports are for two coached teams (--west coached "
                    + "--east coached)");
        }
        java.util.Set<Integer> ports = new java.util.HashSet<>(java.util.List.of(visionPort, actionPort));
        for (int p : new int[] {eastVisionPort, eastActionPort}) {
            if (p < 0 || p > 65535 || (p != 0 && !ports.add(p))) {
                throw new IllegalArgumentException("--east-vision-port and --east-action-port must be free ports "
                        + "0..65535, apart from each other and from --vision-port and --action-port; got " + p);
            }
        }
        return new NetworkSettings.EastTeam(eastVisionPort, eastActionPort,
                TeamSecret.fromOptions(eastSecret, eastSecretFile));
    }

    /**
     * What {@link #configOf} read.
     *
     * @param series the situations to play instead of a match ({@code --scenarios}), or {@code null}
     * @param hosted the sides played by teams written outside SMAS, as the simulator hosts them (not yet loaded)
     */
    public record Parsed(SimConfig config, NetworkSettings network, SituationSeries series, HostedTeams hosted) {
    }

    /** The series of {@code --scenarios}, read and checked, or {@code null} without one. */
    private SituationSeries series() {
        if (scenarios == null) {
            return null;
        }
        if (record != null) {
            throw new IllegalArgumentException("--scenarios cannot be recorded (--record): a match log holds one "
                    + "match");
        }
        return new SituationSeries(SituationFile.read(scenarios, seed));
    }

    SimConfig config() {
        return new SimConfig(headless, new SimConfig.Game(seed, minutes, tickMs, ClockMode.parse(clock),
                team("--west", west), team("--east", east), fclDir),
                new SimConfig.Sockets(bind, visionPort, actionPort, endpoint("--broadcast", broadcast),
                        endpoint("--multicast", multicast), interfaceName),
                new SimConfig.Outputs(record, summary), new SimConfig.Waits(failsafeMs, lockstepTimeoutMs, startWhen));
    }

    /** {@code coached} is a remote side here: the simulator only sees robots commanded over the network. */
    private static TeamKind team(String option, String value) {
        String v = value.trim();
        if (v.equals("coached")) {
            return TeamKind.REMOTE;
        }
        try {
            // a hosted team (teambots:CLASS) is commanded from outside the simulator's own teams: remote
            return TeamHost.Spec.parse(v) != null ? TeamKind.REMOTE : TeamKind.parse(v);
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException(option + ": " + e.getMessage());
        }
    }

    private static SimConfig withHeadless(SimConfig c) {
        return c.toBuilder().headless(true).build();
    }

    private static Endpoint endpoint(String option, String value) {
        if (value == null) {
            return null;
        }
        try {
            return Endpoint.parse(value);
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException(option + ": " + e.getMessage());
        }
    }

    /** {@code --version}. */
    static final class Version implements CommandLine.IVersionProvider {
        @Override
        public String[] getVersion() {
            return new String[] {"smas sim " + Simulator.version() + " (default match " + MatchSetup.DEFAULT_MINUTES
                    + " min at " + MatchSetup.DEFAULT_TICK_MS + " ms)"};
        }
    }
}
