package org.smas.match.experiments;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import org.smas.match.MatchEngineKind;
import org.smas.match.tournament.FailedMatch;
import org.smas.match.tournament.Progress;
import org.smas.match.tournament.SeedRange;
import org.smas.match.tournament.Shard;
import org.smas.match.tournament.TeamOptions;
import org.smas.match.tournament.TeamSpec;
import org.smas.match.tournament.TournamentPlan;
import org.smas.match.tournament.TournamentRunner;
import org.smas.match.launch.Installation;
import org.smas.match.launch.MatchConfig;
import org.smas.protocol.CoordinationMode;
import org.smas.sim.ClockMode;
import org.smas.match.launch.MatchFailure;
import org.smas.match.launch.MatchLauncher;
import org.smas.match.launch.MatchResult;
import org.smas.match.summary.JsonFiles;
import org.smas.match.summary.SummaryPrinter;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.concurrent.Callable;

/**
 * The design's three experiments with real processes, written to docs/RESULTS.md with PNG plots:
 * 1) real-time response time, synchronized vs sequential; 2) pass success over many seeded matches;
 * 3) the coached team and the uncoached baseline against the DMod-style team.
 */
@Command(name = "smas bench experiments", mixinStandardHelpOptions = true, sortOptions = false,
        description = {"Runs the design's experiments with the real processes on this machine and writes",
                "docs/RESULTS.md with the plots docs/results-latency.png, results-passes.png, results-goals.png."})
public final class ExperimentsMain implements Callable<Integer> {

    @Option(names = "--seeds", description = "matches per team in experiments 2 and 3 (default ${DEFAULT-VALUE})")
    int seeds = 100;

    @Option(names = "--first-seed", description = "seeds are FIRST..FIRST+seeds-1 (default ${DEFAULT-VALUE})")
    long firstSeed = 1;

    @Option(names = "--minutes", description = "length of each lockstep match (default ${DEFAULT-VALUE})")
    double minutes = 10;

    @Option(names = "--engine", paramLabel = "inproc|processes", converter = MatchEngineKind.Converter.class,
            description = "engine of experiments 2 and 3 (same matches either way; default ${DEFAULT-VALUE})")
    MatchEngineKind engine = MatchEngineKind.INPROC;

    @Option(names = "--jobs", description = "matches at once in experiments 2 and 3 (default: the cores)")
    int jobs = Runtime.getRuntime().availableProcessors();

    @Option(names = "--speed-matches", description = "5-minute lockstep matches with the seven real processes that "
            + "measure their speed (default ${DEFAULT-VALUE}; 0 skips)")
    int speedMatches = 3;

    @Option(names = "--realtime-minutes", description = "length of each real-time match of experiment 1; 0 skips it "
            + "(default ${DEFAULT-VALUE})")
    double realtimeMinutes = 1;

    @Option(names = "--docs", paramLabel = "DIR", description = "where RESULTS.md and the plots go (default ROOT/docs)")
    Path docs;

    @Option(names = "--work", paramLabel = "DIR", description = "match summaries and logs (default ROOT/target/experiments)")
    Path work;

    public static void main(String[] args) {
        System.setProperty("java.awt.headless", "true");
        System.exit(new CommandLine(new ExperimentsMain()).execute(args));
    }

    @Override
    public Integer call() throws IOException, InterruptedException {
        Installation install = Installation.locate();
        Path docsDir = docs != null ? docs : install.root().resolve("docs");
        Path workDir = work != null ? work : install.root().resolve("target").resolve("experiments");
        Files.createDirectories(docsDir);
        Files.createDirectories(workDir);
        MatchLauncher launcher = new MatchLauncher(install, System.out::println);
        MachineInfo machine = MachineInfo.probe(install.root()); // before this run rewrites the plots
        ExperimentData data = new ExperimentData();
        data.minutes = minutes;
        data.realtimeMinutes = realtimeMinutes;
        data.commandLine = String.format(java.util.Locale.ROOT,
                "--seeds %d --first-seed %d --minutes %s --realtime-minutes %s --engine %s --jobs %d --speed-matches %d",
                seeds, firstSeed, minutes, realtimeMinutes, engine.label(), jobs, speedMatches);
        data.engine = engine.label();

        MatchConfig base = MatchConfig.lockstep(firstSeed, minutes, workDir);
        if (realtimeMinutes > 0) {
            for (CoordinationMode mode : CoordinationMode.values()) {
                MatchConfig c = base.withMinutes(realtimeMinutes).withClockAndMode(ClockMode.REALTIME, mode);
                play(launcher, c, workDir.resolve("realtime-" + mode.label()), data)
                        .ifPresent(s -> data.realtimeByMode.put(mode.label(), s));
            }
        }
        for (int i = 0; i < speedMatches; i++) {
            MatchConfig c = base.withSeed(firstSeed + i).withMinutes(5);
            play(launcher, c, workDir.resolve("speed-" + c.game().seed()), data).ifPresent(data.speed::add);
        }
        long t0 = System.nanoTime();
        playTeams(workDir.resolve("tournament"), data);
        data.teamWallSeconds = (System.nanoTime() - t0) / 1e9;
        data.jobs = jobs;

        if (!data.realtimeByMode.isEmpty()) {
            Plots.latency(new LinkedHashMap<>(data.realtimeByMode), docsDir.resolve("results-latency.png"));
        }
        PassTotals passes = PassTotals.of(data.coached);
        if (passes.kicked() > 0) {
            Plots.passOutcomes(passes, docsDir.resolve("results-passes.png"));
        }
        Map<String, List<? extends JsonNode>> goals = new LinkedHashMap<>();
        goals.put("coached", data.coached);
        goals.put("DMod vs coached", data.coached);
        goals.put("baseline", data.baseline);
        goals.put("DMod vs baseline", data.baseline);
        Plots.goals(goals, docsDir.resolve("results-goals.png"));
        Path results = docsDir.resolve("RESULTS.md");
        Files.writeString(results, ResultsReport.markdown(machine.withLoadNow(), data));
        System.out.println("experiments: wrote " + results);
        return data.failures.isEmpty() ? 0 : 1;
    }

    /**
     * Experiments 2 and 3: the coached team and the uncoached baseline on the same seeds, as a tournament
     * ({@link TournamentRunner}: {@code jobs} at a time; each summary under {@code out/matches/}).
     */
    private void playTeams(Path out, ExperimentData data) throws IOException, InterruptedException {
        if (seeds < 1) {
            return;
        }
        TournamentPlan plan = new TournamentPlan(List.of(TeamSpec.parse("coached", new TeamOptions()),
                TeamSpec.parse("baseline", new TeamOptions())), "dmod", minutes,
                SeedRange.parse(firstSeed + "-" + (firstSeed + seeds - 1)), Shard.WHOLE, engine);
        TournamentRunner.Outcome outcome = new TournamentRunner(engine.runner(), Math.max(1, jobs),
                Progress.forConsole(System.out)).run(plan, out);
        for (FailedMatch f : outcome.failures()) {
            data.failures.add(f.line());
        }
        for (TournamentPlan.Match m : plan.matches()) {
            Path summary = out.resolve("matches").resolve(m.name() + ".json");
            if (Files.isRegularFile(summary)) {
                (m.team() == 0 ? data.coached : data.baseline).add(JsonFiles.readObject(summary));
            }
        }
    }

    private static java.util.Optional<ObjectNode> play(MatchLauncher launcher, MatchConfig c, Path dir,
                                                       ExperimentData data) throws IOException, InterruptedException {
        String what = c.west().label() + " " + c.game().clock().label() + " "
                + (c.coached() != null ? c.coached().mode().label() + " " : "") + "seed " + c.game().seed();
        System.out.println("experiments: " + what + " …");
        try {
            MatchResult r = launcher.play(c.withLogDir(dir));
            ObjectNode s = r.summary();
            JsonFiles.write(dir.resolve("summary.json"), s);
            System.out.print(SummaryPrinter.human(r.report()));
            return java.util.Optional.of(s);
        } catch (MatchFailure e) {
            data.failures.add(what + ": " + e.getMessage());
            System.err.println("experiments: " + what + " FAILED: " + e.getMessage());
            return java.util.Optional.empty();
        }
    }
}
