package org.smas.match;

import org.smas.match.cli.CoachOptions;
import org.smas.match.cli.SecretOptions;
import org.smas.match.cli.StatusLine;
import org.smas.match.inproc.InProcessMatch;
import org.smas.match.launch.Installation;
import org.smas.match.launch.JvmDefaults;
import org.smas.match.launch.MatchConfig;
import org.smas.match.launch.MatchFailure;
import org.smas.match.launch.MatchLauncher;
import org.smas.match.launch.MatchResult;
import org.smas.match.launch.SideSetup;
import org.smas.protocol.CoordinationMode;
import org.smas.sim.ClockMode;
import org.smas.match.summary.JsonFiles;
import org.smas.match.summary.SummaryPrinter;
import org.smas.transport.fault.FaultSpec;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

import java.awt.GraphicsEnvironment;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.Arrays;
import java.util.Comparator;
import java.util.List;
import java.util.concurrent.Callable;
import java.util.stream.Stream;

/** {@code smas match}: a whole local match — simulator, coach and five RCS processes on loopback. */
@Command(name = "smas match", mixinStandardHelpOptions = true, version = "smas match 0.1.0",
        sortOptions = false,
        description = {"Plays one local match: starts the simulator (its control panel when a display is present, "
                + "headless otherwise), the coach and five RCS processes on 127.0.0.1, waits for the end, stops "
                + "every process it started (also on Ctrl-C or when one of them fails) and prints a summary. "
                + "Headless, a status line shows the clock, the score and the passes as the match goes (on a "
                + "terminal one line that updates, elsewhere a line every 10 s). The summary's JSON goes to "
                + "--summary FILE, or to standard output with --json.",
                "In lockstep the match does not depend on timing: the waits for answers default to 20 s and the "
                + "simulator's failsafe to 60 s, so only a hung process ends one early.",
                "Under --faults in lockstep a tick whose frame, instruction or action was lost waits for the "
                + "missing answer (processes: --lockstep-timeout-ms of wall time each, so give a short one; "
                + "inproc: not at all) and the robot keeps its previous command. --engine inproc injects loss and "
                + "dup only, reproducibly (the same --seed and --faults-seed give the same log); the processes "
                + "draw the fates in arrival order, so their matches under faults differ from run to run."},
        exitCodeListHeading = "%nExit codes:%n",
        exitCodeList = {"0:the match was played to its end", "1:a process failed or the match timed out",
                "2:bad command line"})
public final class MatchMain implements Callable<Integer> {

    @Option(names = "--seed", description = "random seed of the simulator (default ${DEFAULT-VALUE})")
    long seed = 1;

    @Option(names = "--minutes", description = "match length in simulated minutes (default ${DEFAULT-VALUE}; the "
            + "design's matches last 60)")
    double minutes = 5;

    @Option(names = "--clock", description = "realtime (40 Hz wall clock) or lockstep (each tick waits for all "
            + "five actions; as fast as the processes go) (default ${DEFAULT-VALUE})")
    String clock = "realtime";

    @Option(names = "--mode", description = "coordination: synchronized or sequential (default ${DEFAULT-VALUE})")
    String mode = "synchronized";

    @Option(names = {"--east", "--opponent"}, paramLabel = "TEAM", description = "the east team, as --west "
            + "(default ${DEFAULT-VALUE})")
    String opponent = "dmod";

    @Option(names = "--west", paramLabel = "TEAM", description = "the west team: coached[:OPTIONS] (or remote: a "
            + "coach + five RCS processes; OPTIONS are coach options, e.g. coached:--pass-policy=design), baseline "
            + "(our behaviours inside the simulator, uncoached), dmod, or teambots:CLASS (a TeamBots team from "
            + "--team-path, hosted by the simulator on either engine) (default coached). Both sides may be coached "
            + "(two coaches, ten RCSs, each team on its own ports and secret); --mode and the coach options below go "
            + "to every coached side, ahead of its own")
    String west = "coached";

    @Option(names = "--team-path", paramLabel = "PATH[:PATH...]", description = "class folders and jars of the "
            + "TeamBots teams (--west/--east teambots:CLASS)")
    String teamPath;

    @Option(names = "--record", paramLabel = "FILE", description = "write the match log here (replay with smas replay)")
    Path record;

    @Option(names = "--summary", paramLabel = "FILE", description = "write the match summary JSON here")
    Path summary;

    @Option(names = "--json", description = "print the match summary JSON on standard output (for scripts); "
            + "everything else goes to standard error")
    boolean json;

    @Option(names = "--base-port", paramLabel = "PORT", description = "coach port; vision and action ports are "
            + "PORT+1 and PORT+2. 0 picks free ports, so matches can run side by side (default ${DEFAULT-VALUE})")
    int basePort = 0;

    @Option(names = "--keep-logs", paramLabel = "DIR", description = "keep every process's output log here "
            + "(without it the logs go to a temporary directory that is kept only when the match fails)")
    Path keepLogs;

    @Option(names = "--headless", description = "no control panel even when a display is present")
    boolean headless;

    @Option(names = "--echo", description = "also print every process's output, prefixed with its name")
    boolean echo;

    @Option(names = "--java-opts", paramLabel = "OPTS", description = "JVM options for every process, e.g. \"-Xmx256m\"; they come after "
            + "the defaults " + JvmDefaults.LISTED + ", which an option on the same subject replaces")
    String javaOpts = "";

    @Option(names = "--rcs-java-opts", paramLabel = "OPTS", description = "extra JVM options for the RCS processes")
    String rcsJavaOpts = "";

    @Option(names = "--timeout", paramLabel = "SECONDS", description = "stop everything when the match has not "
            + "ended by then (default: the match length plus start-up; none with the control panel)")
    Long timeoutSeconds;

    @Option(names = "--lockstep-timeout-ms", paramLabel = "MS", description = "simulator: longest lockstep wait for "
            + "the robots' answers (lockstep default 20000)")
    Integer lockstepTimeoutMs;

    @Option(names = "--failsafe-ms", paramLabel = "MS", description = "simulator: a robot whose actions stopped this "
            + "long is stopped (lockstep default 60000)")
    Integer failsafeMs;

    @Option(names = "--answer-timeout-ms", paramLabel = "MS", description = "RCS: longest lockstep wait for the "
            + "coach's answer to a frame (lockstep default 20000)")
    Integer answerTimeoutMs;

    @Option(names = "--fcl-dir", paramLabel = "DIR", description = "fuzzy rule files for the simulator and the RCSs "
            + "(default: the bundled ones)")
    Path fclDir;

    @Option(names = "--faults", paramLabel = "SPEC", description = "inject network faults into vision frames, "
            + "robot actions and coach instructions, e.g. loss=0.2,delay=5ms,jitter=3ms,dup=0.01,reorder=0.01 "
            + "(--engine inproc: loss and dup only)")
    String faults;

    @Option(names = "--faults-seed", paramLabel = "N", description = "seed of the injected faults (default ${DEFAULT-VALUE})")
    long faultsSeed = 1;

    @Option(names = "--engine", paramLabel = "processes|inproc", converter = MatchEngineKind.Converter.class,
            description = "processes: the simulator, the coach and five RCS JVMs over UDP/TCP; inproc: the same "
                    + "code in this JVM, linked in memory through the protocol codec (lockstep only; no panel; faults: loss and dup) "
                    + "(default ${DEFAULT-VALUE})")
    MatchEngineKind engine = MatchEngineKind.PROCESSES;

    @CommandLine.Mixin
    CoachOptions coachOptions = new CoachOptions();

    @CommandLine.Mixin
    SecretOptions secretOptions = new SecretOptions();

    /** The coached side with the common coach options ahead of its own; a built-in side as it is. */
    private SideSetup withCommonCoachArgs(SideSetup side) {
        if (!side.coached()) {
            return side;
        }
        List<String> args = new java.util.ArrayList<>(coachOptions.args());
        args.addAll(side.coachArgs());
        return side.withCoachArgs(args);
    }

    public static void main(String[] args) {
        System.exit(new CommandLine(new MatchMain()).execute(args));
    }

    @Override
    public Integer call() throws IOException, InterruptedException {
        boolean noDisplay = headless || GraphicsEnvironment.isHeadless() || System.getenv("DISPLAY") == null;
        Path logDir = keepLogs != null ? keepLogs : Files.createTempDirectory("smas-match-");
        MatchConfig config;
        try {
            ClockMode clockMode = ClockMode.parse(clock);
            boolean lockstep = clockMode == ClockMode.LOCKSTEP;
            Duration timeout = timeoutSeconds != null ? Duration.ofSeconds(timeoutSeconds)
                    : noDisplay ? MatchConfig.defaultTimeout(clockMode, minutes) : null;
            CoordinationMode coordination = CoordinationMode.parse(mode);
            SideSetup westSide = withCommonCoachArgs(SideSetup.parse(west, coordination));
            SideSetup eastSide = withCommonCoachArgs(SideSetup.parse(opponent, coordination));
            if (!westSide.coached() && !eastSide.coached() && !coachOptions.args().isEmpty()) {
                throw new IllegalArgumentException("coach options need a coached team on one side");
            }
            if (faults != null) {
                FaultSpec.parse(faults); // a bad spec fails here, before anything starts
            }
            MatchConfig.Builder b = new MatchConfig.Builder().noTimeout()
                    .seed(seed).minutes(minutes).clock(clockMode).west(westSide).east(eastSide).teamPath(teamPath)
                    .record(record).summary(summary).basePort(basePort).logDir(logDir).headless(noDisplay).echo(echo)
                    .javaOpts(split(javaOpts)).rcsJavaOpts(split(rcsJavaOpts)).matchTimeout(timeout)
                    .lockstepTimeoutMs(orDeterministic(lockstepTimeoutMs, lockstep,
                            MatchConfig.DETERMINISTIC_LOCKSTEP_TIMEOUT_MS))
                    .failsafeMs(orDeterministic(failsafeMs, lockstep, MatchConfig.DETERMINISTIC_FAILSAFE_MS))
                    .answerTimeoutMs(orDeterministic(answerTimeoutMs, lockstep,
                            MatchConfig.DETERMINISTIC_ANSWER_TIMEOUT_MS))
                    .fclDir(fclDir).secret(secretOptions.source(engine));
            config = (faults == null ? b : b.faults(faults).faultsSeed(faultsSeed)).build();
            engine.check(config);
        } catch (IllegalArgumentException e) {
            System.err.println("smas match: " + e.getMessage());
            dropTemporaryLogs(logDir);
            return 2;
        }
        if (engine == MatchEngineKind.INPROC) {
            // one JVM, no process logs: the temporary directory holds only the simulator's summary
            int rc = playInProcess(config);
            dropTemporaryLogs(logDir);
            return rc;
        }
        StatusLine status = statusLine(config);
        MatchLauncher launcher = new MatchLauncher(Installation.locate(), console()::println,
                status == null ? s -> { } : status);
        console().println("smas match: logs in " + logDir.toAbsolutePath());
        MatchResult result;
        try {
            result = launcher.play(config);
        } catch (MatchFailure e) {
            finish(status);
            System.err.println("smas match: FAILED: " + e.getMessage());
            System.err.println("smas match: every process's log is in " + logDir.toAbsolutePath());
            return 1;
        } catch (IllegalStateException e) {
            finish(status);
            System.err.println("smas match: " + e.getMessage());
            return 1;
        }
        finish(status);
        for (MatchResult.ProcessRecord p : result.processes()) {
            if (p.killed()) {
                console().println("smas match: " + p.name() + " did not stop when asked and was killed");
            }
        }
        printSummary(result);
        dropTemporaryLogs(logDir);
        return 0;
    }

    private int playInProcess(MatchConfig config) throws IOException, InterruptedException {
        StatusLine status = statusLine(config);
        MatchResult result;
        try {
            result = InProcessMatch.play(config, status);
        } catch (MatchFailure e) {
            finish(status);
            System.err.println("smas match: FAILED: " + e.getMessage());
            return 1;
        }
        finish(status);
        printSummary(result);
        return 0;
    }

    /** The human summary for a person; the JSON only in the --summary file, or on standard output with --json. */
    private void printSummary(MatchResult result) {
        PrintStream human = console();
        human.print(SummaryPrinter.human(result.report()));
        if (summary != null) {
            human.println("summary: " + summary.toAbsolutePath());
        }
        if (json) {
            System.out.println(JsonFiles.pretty(result.summary()));
        }
    }

    /**
     * The live status line of a headless match (the control panel shows the match itself; with --echo the
     * processes' lines would break it): one updating line on a terminal, a plain line now and then elsewhere.
     */
    private StatusLine statusLine(MatchConfig config) {
        return config.processes().headless() && !echo ? StatusLine.on(console(), System.console() != null) : null;
    }

    private static void finish(StatusLine status) {
        if (status != null) {
            status.finish();
        }
    }

    /** Where lines for a person go: standard output, or standard error when it carries the JSON. */
    private PrintStream console() {
        return json ? System.err : System.out;
    }

    /** A value given on the command line; else, in lockstep, the one that keeps the match deterministic. */
    static Integer orDeterministic(Integer given, boolean lockstep, int deterministic) {
        return given != null ? given : lockstep ? Integer.valueOf(deterministic) : null;
    }

    static List<String> split(String opts) {
        return opts == null || opts.isBlank() ? List.of() : Arrays.asList(opts.trim().split("\\s+"));
    }

    /** Deletes the log directory unless the user asked to keep it (--keep-logs). */
    private void dropTemporaryLogs(Path logDir) throws IOException {
        if (keepLogs == null) {
            deleteTree(logDir);
        }
    }

    private static void deleteTree(Path dir) throws IOException {
        try (Stream<Path> s = Files.walk(dir)) {
            for (Path p : s.sorted(Comparator.reverseOrder()).toList()) {
                Files.deleteIfExists(p);
            }
        }
    }
}
