package org.smas.match.tournament;

import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.Callable;
import java.util.function.Function;
import org.smas.match.MatchEngineKind;
import org.smas.sim.play.TeamKind;
import org.smas.match.MatchRunner;
import org.smas.match.cli.SecretOptions;
import org.smas.match.launch.JvmDefaults;
import org.smas.match.launch.MatchConfig;
import org.smas.match.summary.JsonFiles;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import org.smas.protocol.Side;
import org.smas.match.launch.SideSetup;

/** {@code smas tournament}: many matches, one table; {@code smas tournament merge} combines shards. */
@Command(name = "smas tournament", mixinStandardHelpOptions = true, version = "smas tournament 0.1.0",
        sortOptions = false,
        description = {"Plays one team (or two, compared on the same seeds) on one side (--side; west unless told) "
                + "against a team on the other side over a "
                + "range of seeds, several matches at a time, and writes one table: DIR/matches/<team>-<seed>.json "
                + "(each match's summary, as smas match --summary), DIR/logs/<team>-<seed>/ (its logs), "
                + "matches.csv, aggregate.json, tournament.md, goals.png, passes.png, results.png.",
                "Every match is a headless lockstep match, so the same seeds give the same aggregate however many "
                        + "--jobs play them and however they are sharded.",
                "--faults: on the inproc engine loss and dup only, and reproducible like the rest (every match "
                        + "draws its fates from --faults-seed); a lost frame, instruction or action costs the robot "
                        + "that tick (it keeps its previous command). On the processes engine each loss costs "
                        + "a lockstep wait of wall time and the fates follow arrival order.",
                "",
                "--side east plays the team under test (--east, default coached, or --compare's two) east against "
                        + "--west (default dmod): e.g. --side east --compare coached baseline. The opponent may be "
                        + "coached too (two coaches, ten RCSs): e.g. --compare coached coached:--formation=design "
                        + "--east coached:--pass-policy=design.",
                "",
                "TEAM is coached, baseline or dmod, optionally followed by that side's own options (any of "
                        + "--mode, --fcl-dir, --faults, --faults-seed and the coach options below), which override "
                        + "the common ones: after a colon for one option, or quoted with spaces:",
                "  --compare coached baseline",
                "  --compare \"coached --pass-policy design\" \"coached --pass-policy smart\"",
                "  --compare coached coached:--hysteresis=1000",
                "The comparison pairs the two teams' matches by seed and reports the mean difference (first minus "
                        + "second) of goals for/against, goal difference, wins, points, passes, with a paired "
                        + "bootstrap 95 %% confidence interval and the Wilcoxon signed-rank test (normal "
                        + "approximation).",
                "",
                "Sharding: --shard K/N plays every N-th seed starting at the K-th; 'smas tournament merge --out DIR "
                        + "SHARD_DIR...' combines the shards into what one run gives (docs/CLUSTER.md: Slurm and "
                        + "Kubernetes).",
                ""},
        exitCodeListHeading = "%nExit codes:%n",
        exitCodeList = {"0:every match was played to its end", "1:a match failed (the others were played)",
                "2:bad command line (no match was started)"})
public final class TournamentMain implements Callable<Integer> {

    @Option(names = "--seeds", paramLabel = "FIRST-LAST|N", converter = SeedConverter.class,
            description = "the seeds: a range (1-200) or a count (50 = 1-50) (default ${DEFAULT-VALUE})")
    SeedRange seeds = new SeedRange(1, 10);

    @Option(names = "--minutes", paramLabel = "M", description = "simulated minutes per match (default ${DEFAULT-VALUE})")
    double minutes = 5;

    @Option(names = "--west", paramLabel = "TEAM", description = "the west team: coached (coach + five RCSs), "
            + "baseline (our behaviours, uncoached) or dmod (default: coached, or dmod with --side east)")
    String west;

    @Option(names = "--east", paramLabel = "TEAM", description = "the east team, likewise (default: dmod, or "
            + "coached with --side east); the opponent may also be teambots:CLASS (with --team-path)")
    String east;

    @Option(names = "--team-path", paramLabel = "PATH[:PATH...]", description = "class folders and jars of a "
            + "TeamBots opponent (--west/--east teambots:CLASS; either engine)")
    String teamPath;

    @Option(names = "--side", paramLabel = "west|east", description = "the side of the team under test (--compare's "
            + "two, or the one team) (default ${DEFAULT-VALUE})")
    String side = "west";

    @Option(names = "--compare", arity = "2", paramLabel = "TEAM", description = "play both teams on --side on the "
            + "same seeds and report the paired difference (instead of --west, or --east with --side east)")
    List<String> compare;

    @Option(names = "--engine", paramLabel = "inproc|processes", converter = MatchEngineKind.Converter.class,
            description = "inproc: each match in this JVM; processes: the simulator, the coach and five RCS JVMs "
                    + "per match (default inproc)")
    MatchEngineKind engine = MatchEngineKind.INPROC;

    @Option(names = "--jobs", paramLabel = "N", description = "matches played at a time (default: the cores, "
            + "${DEFAULT-VALUE})")
    int jobs = Runtime.getRuntime().availableProcessors();

    @Option(names = "--shard", paramLabel = "K/N", converter = ShardConverter.class, description = "play only every "
            + "N-th seed starting at the K-th (default ${DEFAULT-VALUE}: all)")
    Shard shard = Shard.WHOLE;

    @Option(names = "--out", paramLabel = "DIR", description = "output folder; must not hold a tournament already, "
            + "unless --resume (default ${DEFAULT-VALUE})")
    Path out = Path.of("target", "tournament");

    @Mixin
    TeamOptions common = new TeamOptions();

    @Mixin
    SecretOptions secretOptions = new SecretOptions();

    @Option(names = "--resume", description = "go on with the tournament DIR holds (same options): play only "
            + "the matches it has no summary of (those not played yet, and those that failed)")
    boolean resume;

    @Option(names = "--record", description = "write each match's log to DIR/logs/<team>-<seed>/match.log (replay "
            + "with smas replay)")
    boolean record;

    @Option(names = "--timeout", paramLabel = "SECONDS", description = "a match not ended by then fails (default: "
            + "the match length plus start-up)")
    Long timeoutSeconds;

    @Option(names = "--java-opts", paramLabel = "OPTS", description = "processes engine: JVM options for every "
            + "process, e.g. \"-Xmx256m\" (after the defaults " + JvmDefaults.LISTED + ", which an option on the same "
            + "subject replaces)")
    String javaOpts = "";

    @Option(names = "--rcs-java-opts", paramLabel = "OPTS", description = "processes engine: extra JVM options for "
            + "the RCS processes")
    String rcsJavaOpts = "";

    private final Function<MatchEngineKind, MatchRunner> runners;
    private final PrintStream stdout;
    private final PrintStream stderr;
    private final Progress progress;

    public TournamentMain(Function<MatchEngineKind, MatchRunner> runners, PrintStream stdout, PrintStream stderr,
                          Progress progress) {
        this.runners = runners;
        this.stdout = stdout;
        this.stderr = stderr;
        this.progress = progress;
    }

    public static void main(String[] args) {
        System.setProperty("java.awt.headless", "true");
        Progress progress = Progress.forConsole(System.out);
        System.exit(commandLine(MatchEngineKind::runner, System.out, System.err, progress).execute(args));
    }

    /** The command line with {@code merge}, its matches played by {@code runners} (tests give a fake). */
    public static CommandLine commandLine(Function<MatchEngineKind, MatchRunner> runners, PrintStream stdout,
                                          PrintStream stderr, Progress progress) {
        CommandLine cl = new CommandLine(new TournamentMain(runners, stdout, stderr, progress));
        cl.addSubcommand("merge", new Merge(stdout, stderr));
        cl.setOut(new java.io.PrintWriter(stdout, true));
        cl.setErr(new java.io.PrintWriter(stderr, true));
        cl.setParameterExceptionHandler((e, args) -> {
            String name = e.getCommandLine().getCommandName();
            String cmd = name.startsWith("smas") ? name : "smas tournament " + name;
            e.getCommandLine().getErr().println(cmd + ": " + e.getMessage().lines().findFirst().orElse("")
                    + " (" + cmd + " --help lists the options)");
            return CommandLine.ExitCode.USAGE;
        });
        return cl;
    }

    /** The plan the options describe; a bad value is refused here, before any match starts. */
    TournamentPlan plan() {
        if (jobs < 1) {
            throw new IllegalArgumentException("--jobs must be at least 1, not " + jobs);
        }
        Side on = switch (side) {
            case "west" -> Side.WEST;
            case "east" -> Side.EAST;
            default -> throw new IllegalArgumentException("--side must be west or east, not '" + side + "'");
        };
        String tested = on == Side.WEST ? west : east;
        String flag = on == Side.WEST ? "--west" : "--east";
        List<TeamSpec> teams = new ArrayList<>();
        if (compare != null) {
            if (tested != null) {
                throw new IllegalArgumentException(flag + " and --compare do not go together: --compare names both "
                        + on.name().toLowerCase(java.util.Locale.ROOT) + " teams");
            }
            for (String c : compare) {
                teams.add(TeamSpec.parse(c, common));
            }
        } else {
            String w = tested != null ? tested : "coached";
            if (TeamSpec.westOf(SideSetup.Written.of(w).team()) != TeamKind.REMOTE && common.hasCoachOptions()) {
                throw new IllegalArgumentException("coach options need the coached team, not " + flag + " " + w);
            }
            teams.add(TeamSpec.parse(w, common));
        }
        if (timeoutSeconds != null && timeoutSeconds < 1) {
            throw new IllegalArgumentException("--timeout must be at least 1 second, not " + timeoutSeconds);
        }
        String opponent = on == Side.WEST ? (east != null ? east : "dmod") : (west != null ? west : "dmod");
        TournamentPlan plan = new TournamentPlan(teams, on, opponent, minutes, seeds, shard, engine);
        for (TeamSpec t : teams) {
            MatchConfig c = tune(plan.config(new TournamentPlan.Match(0, t, seeds.first()), out.resolve("logs")));
            engine.check(c);
        }
        return plan;
    }

    @Override
    public Integer call() throws IOException, InterruptedException {
        TournamentPlan plan;
        Map<String, MatchRow> done = Map.of();
        try {
            plan = plan();
            Path planFile = out.resolve(ShardResults.PLAN);
            if (Files.exists(planFile)) {
                if (!resume) {
                    throw new IllegalArgumentException(out + " already holds a tournament; give another --out, "
                            + "delete it, or --resume it");
                }
                String held;
                try {
                    held = JsonFiles.readObject(planFile).toString();
                } catch (IOException e) {
                    throw new IllegalArgumentException(planFile + " cannot be read: " + e.getMessage());
                }
                if (!held.equals(plan.toJson().toString())) {
                    throw new IllegalArgumentException(out + " holds another tournament (" + held + "); --resume "
                            + "needs the same seeds, minutes, teams, engine and shard");
                }
                done = TournamentRunner.alreadyPlayed(plan, out);
            }
        } catch (IllegalArgumentException e) {
            stderr.println("smas tournament: " + e.getMessage());
            return CommandLine.ExitCode.USAGE;
        }
        MatchRunner runner = runners.apply(engine);
        Files.createDirectories(out);
        JsonFiles.write(out.resolve(ShardResults.PLAN), plan.toJson());
        int count = plan.matches().size();
        stdout.println("smas tournament: " + count + " matches (" + String.join(" vs ", labels(plan)) + " against "
                + plan.opponent() + (plan.side() == Side.WEST ? "" : " (west)") + ", seeds " + seeds + (shard.whole() ? "" : ", shard " + shard) + ", " + minutes
                + " min) on " + jobs + " jobs, engine " + engine.label() + "; output in " + out.toAbsolutePath());
        if (!done.isEmpty()) {
            stdout.println("smas tournament: resuming: " + done.size() + " of " + count + " matches already played");
        }
        long start = System.nanoTime();
        // stopped (Ctrl-C, SIGTERM, a scheduler's time limit): say how far it got and how to go on
        java.util.concurrent.atomic.AtomicBoolean finished = new java.util.concurrent.atomic.AtomicBoolean();
        Thread onStop = new Thread(() -> {
            if (!finished.get()) {
                stderr.println(System.lineSeparator() + "smas tournament: stopped with " + progress.count()
                        + " matches played; the same command with --resume goes on");
            }
        }, "tournament-stop");
        Runtime.getRuntime().addShutdownHook(onStop);
        TournamentRunner.Outcome o;
        try {
            o = new TournamentRunner(runner, jobs, progress, this::tune).run(plan, out, done);
        } finally {
            finished.set(true);
            try {
                Runtime.getRuntime().removeShutdownHook(onStop);
            } catch (IllegalStateException e) {
                // already shutting down
            }
        }
        TournamentReport.write(out, plan, o.rows(), o.failures());
        return finish(stdout, stderr, "smas tournament", out, plan, o.rows(), o.failures(),
                (System.nanoTime() - start) / 1e9);
    }

    /** The run-time settings: they change how a match runs, never its result, so the plan leaves them out. */
    MatchConfig tune(MatchConfig c) {
        return c.with(b -> {
            MatchConfig.Builder t = b.javaOpts(words(javaOpts)).rcsJavaOpts(words(rcsJavaOpts)).teamPath(teamPath)
                    .secret(secretOptions.source(engine));
            if (timeoutSeconds != null) {
                t = t.matchTimeout(java.time.Duration.ofSeconds(timeoutSeconds));
            }
            return record ? t.record(c.outputs().logDir().resolve("match.log")) : t;
        });
    }

    private static List<String> words(String s) {
        return s == null || s.isBlank() ? List.of() : List.of(s.trim().split("\\s+"));
    }

    static List<String> labels(TournamentPlan plan) {
        return plan.teams().stream().map(TeamSpec::label).toList();
    }

    static int finish(PrintStream stdout, PrintStream stderr, String cmd, Path out, TournamentPlan plan,
                      List<MatchRow> rows, List<FailedMatch> failures, double wallSeconds) {
        for (Aggregate.TeamTotals t : Aggregate.totals(plan, rows, failures)) {
            stdout.printf(java.util.Locale.ROOT, "%s: %s: %d matches, %d-%d-%d (W-D-L), goals %d-%d, passes %d/%d "
                            + "completed%n", cmd, t.team(), t.matches(), t.wins(), t.draws(), t.losses(), t.goalsFor(),
                    t.goalsAgainst(), t.passesCompleted(), t.passesKicked());
        }
        for (Aggregate.Difference d : Aggregate.differences(plan, rows)) {
            if (d.metric().equals("goal_diff") || d.metric().equals("points")) {
                stdout.printf(java.util.Locale.ROOT, "%s: %s a-b mean %.3f, 95%% CI %s, Wilcoxon p %.4f (%d pairs)%n",
                        cmd, d.metric(), d.meanDiff(), d.ci() == null ? "-" : String.format(java.util.Locale.ROOT,
                                "[%.3f, %.3f]", d.ci().low(), d.ci().high()), d.wilcoxon().p(), d.pairs());
            }
        }
        if (wallSeconds >= 0) {
            stdout.printf(java.util.Locale.ROOT, "%s: wall time %.1f s%n", cmd, wallSeconds);
        }
        stdout.println(cmd + ": wrote " + out.resolve(TournamentReport.MARKDOWN).toAbsolutePath());
        if (failures.isEmpty()) {
            return 0;
        }
        for (FailedMatch f : TournamentReport.sortedFailures(plan, failures)) {
            stderr.println(cmd + ": " + f.line());
        }
        stderr.println(cmd + ": " + failures.size() + " of " + (rows.size() + failures.size()) + " matches failed");
        return 1;
    }

    /** {@code smas tournament merge --out DIR SHARD_DIR...}. */
    @Command(name = "merge", mixinStandardHelpOptions = true, sortOptions = false,
            description = {"Combines the folders of a tournament's shards (--shard 1/N … N/N of the same plan) into "
                    + "the folder one unsharded run would have written: the same matches.csv, aggregate.json, "
                    + "tournament.md and plots, and every match's summary under matches/ (the logs stay where they "
                    + "are). Refuses shards of different plans, a shard twice, and missing or unfinished shards."},
            exitCodeListHeading = "%nExit codes:%n",
            exitCodeList = {"0:merged; every match had been played", "1:merged; some matches had failed",
                    "2:bad command line or shards that do not make one tournament"})
    static final class Merge extends ShardMerge<ShardResults> {

        Merge(PrintStream stdout, PrintStream stderr) {
            super("tournament", stdout, stderr);
        }

        @Override
        protected String planFile() {
            return ShardResults.PLAN;
        }

        @Override
        protected ShardResults load(Path dir) throws IOException {
            return ShardResults.load(dir);
        }

        @Override
        protected Object plan(ShardResults shard) {
            return shard.plan().describe().toString();
        }

        @Override
        protected Shard shard(ShardResults shard) {
            return shard.plan().shard();
        }

        @Override
        protected int write(Path out, List<ShardResults> shards) throws IOException {
            TournamentPlan plan = shards.get(0).plan().withShard(Shard.WHOLE);
            List<MatchRow> rows = new ArrayList<>();
            List<FailedMatch> failures = new ArrayList<>();
            Files.createDirectories(out.resolve("matches"));
            for (ShardResults s : shards) {
                rows.addAll(s.rows());
                failures.addAll(s.failures());
                for (Map.Entry<String, com.fasterxml.jackson.databind.node.ObjectNode> e : s.summaries().entrySet()) {
                    JsonFiles.write(out.resolve("matches").resolve(e.getKey() + ".json"), e.getValue());
                }
            }
            rows = TournamentRunner.sorted(plan, rows);
            JsonFiles.write(out.resolve(ShardResults.PLAN), plan.toJson());
            TournamentReport.write(out, plan, rows, failures);
            stdout.println(command() + ": " + shards.size() + " shards, " + (rows.size() + failures.size())
                    + " matches");
            return finish(stdout, stderr, command(), out, plan, rows, failures, -1);
        }
    }

    /** Picocli: {@code --seeds 1-200} or {@code --seeds 50}. */
    static final class SeedConverter implements CommandLine.ITypeConverter<SeedRange> {
        @Override
        public SeedRange convert(String value) {
            try {
                return SeedRange.parse(value);
            } catch (IllegalArgumentException e) {
                throw new CommandLine.TypeConversionException(e.getMessage());
            }
        }
    }

    /** Picocli: {@code --shard K/N}. */
    static final class ShardConverter implements CommandLine.ITypeConverter<Shard> {
        @Override
        public Shard convert(String value) {
            try {
                return Shard.parse(value);
            } catch (IllegalArgumentException e) {
                throw new CommandLine.TypeConversionException(e.getMessage());
            }
        }
    }
}
