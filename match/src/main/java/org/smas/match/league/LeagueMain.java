package org.smas.match.league;

import java.io.IOException;
import java.io.PrintStream;
import java.io.PrintWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import java.util.function.UnaryOperator;
import org.smas.match.MatchEngineKind;
import org.smas.match.launch.MatchConfig;
import org.smas.match.summary.JsonFiles;
import org.smas.match.tournament.Progress;
import org.smas.match.tournament.SeedRange;
import org.smas.match.tournament.Shard;
import org.smas.match.tournament.ShardMerge;
import org.smas.match.tournament.TeamOptions;
import org.smas.teambots.load.TeamPath;
import org.smas.teambots.load.TeamRefused;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/** {@code smas league}: a round robin of several teams; {@code smas league merge} combines shards. */
@Command(name = "smas league", mixinStandardHelpOptions = true, version = "smas league 0.1.0", sortOptions = false,
        description = {"Plays a round robin: every pair of --teams on the same seeds (with --both-sides each pair "
                + "twice a seed, the sides swapped; else the first-named team plays west), several matches at a "
                + "time, and writes DIR/league.json (standings in table order with each team's Bradley–Terry rating "
                + "and its 95 %% bootstrap CI, the head-to-head records), league.csv (one row per match), league.md, "
                + "standings.png, head-to-head.png, and each match's outcome in DIR/matches/.",
                "Every match is a headless lockstep match, so the same seeds give the same files, byte for byte, "
                        + "however many --jobs play them and however they are sharded and merged.",
                "",
                "TEAM is coached[:options] (the coach options below, or after a colon, e.g. "
                        + "coached:--pass-policy=design), baseline, dmod, or teambots:CLASS (a TeamBots team from "
                        + "--team-path). Any two teams meet on either side, two coached teams too (two coaches, ten "
                        + "RCSs); the simulator hosts TeamBots teams on either engine. A league with a pairing the "
                        + "engine cannot play is refused before it starts, naming the pair.",
                "",
                "Sharding: --shard K/N plays every N-th seed starting at the K-th; 'smas league merge --out DIR "
                        + "SHARD_DIR...' combines the shards (docs/LEAGUE.md).",
                ""},
        exitCodeListHeading = "%nExit codes:%n",
        exitCodeList = {"0:every match was played to its end", "1:a match failed (the others were played)",
                "2:bad command line or a pairing the engines cannot play (no match was started)"})
public final class LeagueMain implements Callable<Integer> {

    /** Makes the league's matches (the tests give a fake). */
    @FunctionalInterface
    public interface Matches {
        LeagueMatches open(LeaguePlan plan, TeamPath teamPath, UnaryOperator<MatchConfig> tuning) throws TeamRefused;
    }

    @Option(names = "--teams", arity = "1..*", paramLabel = "TEAM", description = "the teams, at least two "
            + "(required)")
    List<String> teams;

    @Option(names = "--seeds", paramLabel = "FIRST-LAST|N", description = "the seeds every pair plays: a range "
            + "(1-50) or a count (default ${DEFAULT-VALUE})")
    String seeds = "1-10";

    @Option(names = "--minutes", paramLabel = "M", description = "simulated minutes per match (default ${DEFAULT-VALUE})")
    double minutes = 5;

    @Option(names = "--both-sides", description = "every pair plays each seed twice, each team once on each side")
    boolean bothSides;

    @Option(names = "--engine", paramLabel = "inproc|processes", converter = MatchEngineKind.Converter.class,
            description = "inproc: each match in this JVM; processes: the simulator, the coach and five RCS JVMs per "
                    + "coached match (default inproc)")
    MatchEngineKind engine = MatchEngineKind.INPROC;

    @Option(names = "--jobs", paramLabel = "N", description = "matches played at a time (default: the cores, "
            + "${DEFAULT-VALUE})")
    int jobs = Runtime.getRuntime().availableProcessors();

    @Option(names = "--shard", paramLabel = "K/N", description = "play only every N-th seed starting at the K-th "
            + "(default 1/1: all)")
    String shard = "1/1";

    @Option(names = "--team-path", paramLabel = "PATH[:PATH...]", description = "class folders and jars of the "
            + "teambots:CLASS teams")
    String teamPath;

    @Option(names = "--out", paramLabel = "DIR", description = "output folder; must not hold a league already "
            + "(default ${DEFAULT-VALUE})")
    Path out = Path.of("target", "league");

    @Option(names = "--timeout", paramLabel = "SECONDS", description = "a match not ended by then fails (default: "
            + "the match length plus start-up)")
    Long timeoutSeconds;

    @Mixin
    TeamOptions common = new TeamOptions();

    private final Matches matches;
    private final PrintStream stdout;
    private final PrintStream stderr;
    private final Progress progress;

    public LeagueMain(Matches matches, PrintStream stdout, PrintStream stderr, Progress progress) {
        this.matches = matches;
        this.stdout = stdout;
        this.stderr = stderr;
        this.progress = progress;
    }

    public static void main(String[] args) {
        System.setProperty("java.awt.headless", "true");
        System.exit(commandLine(LeagueMain::engineMatches, System.out, System.err, new Progress(System.out,
                System.console() != null, System::nanoTime, "league"))
                .execute(args));
    }

    /** The real engines: the plan's engine for built-in and coached teams, TeamBots teams in this JVM. */
    static LeagueMatches engineMatches(LeaguePlan plan, TeamPath path, UnaryOperator<MatchConfig> tuning)
            throws TeamRefused {
        return new EngineMatches(plan.engine(), plan.engine().runner(), plan.teams(), path, tuning);
    }

    public static CommandLine commandLine(Matches matches, PrintStream stdout, PrintStream stderr, Progress progress) {
        CommandLine cl = new CommandLine(new LeagueMain(matches, stdout, stderr, progress));
        LeagueMain league = cl.getCommand();
        cl.addSubcommand("merge", new Merge(league));
        cl.setOut(new PrintWriter(stdout, true));
        cl.setErr(new PrintWriter(stderr, true));
        cl.setParameterExceptionHandler(LeagueMain::usage);
        return cl;
    }

    /** A bad command line: its first line, and where the options are listed. */
    private static int usage(CommandLine.ParameterException e, String[] args) {
        CommandLine c = e.getCommandLine();
        String cmd = c.getCommand() instanceof Merge ? "smas league merge" : "smas league";
        c.getErr().println(cmd + ": " + e.getMessage().lines().findFirst().orElse("") + " (" + cmd
                + " --help lists the options)");
        return CommandLine.ExitCode.USAGE;
    }

    /** The plan the options describe; a bad value is refused here, before any match starts. */
    LeaguePlan plan() {
        if (jobs < 1) {
            throw new IllegalArgumentException("--jobs must be at least 1, not " + jobs);
        }
        if (timeoutSeconds != null && timeoutSeconds < 1) {
            throw new IllegalArgumentException("--timeout must be at least 1 second, not " + timeoutSeconds);
        }
        List<LeagueTeam> parsed = new ArrayList<>();
        for (String t : teams == null ? List.<String>of() : teams) {
            parsed.add(LeagueTeam.parse(t, common));
        }
        return new LeaguePlan(parsed, SeedRange.parse(seeds), minutes, bothSides, Shard.parse(shard), engine);
    }

    private MatchConfig tune(MatchConfig c) {
        return timeoutSeconds == null ? c : c.with(b -> b.matchTimeout(Duration.ofSeconds(timeoutSeconds)));
    }

    @Override
    public Integer call() throws IOException, InterruptedException {
        LeaguePlan plan;
        LeagueMatches played;
        TeamPath path = null;
        try {
            plan = plan();
            if (Files.exists(out.resolve(LeaguePlan.FILE))) {
                throw new IllegalArgumentException(out + " already holds a league; give another --out or delete it");
            }
            path = teamPath == null ? null : TeamPath.parse(teamPath);
            played = matches.open(plan, path, this::tune);
            for (Fixture f : plan.pairings()) {
                played.check(f);
            }
        } catch (IllegalArgumentException e) {
            stderr.println("smas league: " + e.getMessage());
            close(path);
            return CommandLine.ExitCode.USAGE;
        } catch (TeamRefused e) {
            stderr.println("smas league: before kick-off: " + e.getMessage());
            close(path);
            return CommandLine.ExitCode.USAGE;
        }
        try {
            Files.createDirectories(out);
            JsonFiles.write(out.resolve(LeaguePlan.FILE), plan.toJson());
            stdout.println("smas league: " + plan.fixtures().size() + " matches (" + String.join(", ",
                    plan.teams().stream().map(LeagueTeam::label).toList()) + "; seeds " + plan.seeds()
                    + (plan.shard().whole() ? "" : ", shard " + plan.shard()) + ", " + minutes + " min"
                    + (bothSides ? ", both sides" : "") + ") on " + jobs + " jobs, engine " + engine.label()
                    + "; output in " + out.toAbsolutePath());
            long start = System.nanoTime();
            LeagueResults results = new LeagueRunner(played, jobs, progress).run(plan, out);
            LeagueReport.Tables tables = LeagueReport.write(out, results);
            stdout.printf(Locale.ROOT, "smas league: wall time %.1f s%n", (System.nanoTime() - start) / 1e9);
            return finish(stdout, stderr, "smas league", out, results, tables);
        } finally {
            close(path);
        }
    }

    private static void close(TeamPath path) throws IOException {
        if (path != null) {
            path.close();
        }
    }

    /** Prints the table and any failures; the exit code. */
    static int finish(PrintStream stdout, PrintStream stderr, String cmd, Path out, LeagueResults r,
                      LeagueReport.Tables tables) {
        for (Standings.Row s : tables.standings()) {
            stdout.printf(Locale.ROOT, "%s: %-24s %3d played %3d-%d-%d (W-D-L) goals %d-%d, %d points, rating %s%n",
                    cmd, s.team(), s.played(), s.won(), s.drawn(), s.lost(), s.goalsFor(), s.goalsAgainst(),
                    s.points(), LeagueReport.fmt(s.rating(), "%.0f"));
        }
        stdout.println(cmd + ": wrote " + out.resolve(LeagueReport.MARKDOWN).toAbsolutePath());
        if (r.failures().isEmpty()) {
            return 0;
        }
        r.failures().forEach(f -> stderr.println(cmd + ": " + f.fixture().pair() + " seed " + f.fixture().seed()
                + " failed: " + f.reason()));
        return 1;
    }

    /** {@code smas league merge --out DIR SHARD_DIR...}. */
    @Command(name = "merge", mixinStandardHelpOptions = true, sortOptions = false,
            description = {"Combines the folders of a league's shards (--shard 1/N … N/N of the same league) into "
                    + "the folder one unsharded run would have written: the same league.json, league.csv, league.md, "
                    + "plots and matches/. Refuses shards of different leagues, a shard twice, and missing or "
                    + "unfinished shards."},
            exitCodeListHeading = "%nExit codes:%n",
            exitCodeList = {"0:merged; every match had been played", "1:merged; some matches had failed",
                    "2:bad command line or shards that do not make one league"})
    static final class Merge extends ShardMerge<LeagueResults> {

        Merge(LeagueMain league) {
            super("league", league.stdout, league.stderr);
        }

        @Override
        protected String planFile() {
            return LeaguePlan.FILE;
        }

        @Override
        protected LeagueResults load(Path dir) throws IOException {
            return LeagueResults.load(dir, LeagueResults.plan(dir));
        }

        @Override
        protected Object plan(LeagueResults shard) {
            return shard.plan().describe();
        }

        @Override
        protected Shard shard(LeagueResults shard) {
            return shard.plan().shard();
        }

        @Override
        protected int write(Path out, List<LeagueResults> shards) throws IOException {
            LeagueResults merged = LeagueResults.merge(shards.get(0).plan().withShard(Shard.WHOLE), shards);
            Files.createDirectories(out.resolve(LeagueResults.MATCHES));
            JsonFiles.write(out.resolve(LeaguePlan.FILE), merged.plan().toJson());
            for (Played p : merged.played()) {
                LeagueResults.write(out, p);
            }
            LeagueResults.writeFailures(out, merged.failures());
            LeagueReport.Tables tables = LeagueReport.write(out, merged);
            stdout.println(command() + ": " + shards.size() + " shards, " + merged.plan().fixtures().size()
                    + " matches");
            return finish(stdout, stderr, command(), out, merged, tables);
        }
    }
}
