package org.smas.match.tournament;

import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Map;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.function.UnaryOperator;
import org.smas.match.MatchRunner;
import org.smas.match.launch.MatchConfig;
import org.smas.match.launch.MatchResult;
import org.smas.match.summary.JsonFiles;

/**
 * Plays a plan's matches on {@code jobs} threads, each match with its own configuration and log folder
 * {@code OUT/logs/<team>-<seed>/}, and writes each summary to {@code OUT/matches/<team>-<seed>.json} (the
 * {@code smas match --summary} format, plus the tournament's {@code team} label). A match that fails is
 * recorded with its seed and log folder; the others go on.
 */
public final class TournamentRunner {
    private final MatchRunner runner;
    private final int jobs;
    private final Progress progress;
    private final UnaryOperator<MatchConfig> tuning;

    public TournamentRunner(MatchRunner runner, int jobs, Progress progress) {
        this(runner, jobs, progress, UnaryOperator.identity());
    }

    /**
     * @param tuning run-time settings for every match that do not change its result (JVM options, time-out,
     *               recording), applied to the plan's configuration
     */
    public TournamentRunner(MatchRunner runner, int jobs, Progress progress, UnaryOperator<MatchConfig> tuning) {
        if (jobs < 1) {
            throw new IllegalArgumentException("jobs must be at least 1, not " + jobs);
        }
        this.runner = runner;
        this.jobs = jobs;
        this.progress = progress;
        this.tuning = tuning;
    }

    /** What a run played, in order of team and seed. */
    public record Outcome(List<MatchRow> rows, List<FailedMatch> failures) {
    }

    private sealed interface Played permits Ok, Failed {
    }

    private record Ok(MatchRow row) implements Played {
    }

    private record Failed(FailedMatch failure) implements Played {
    }

    public Outcome run(TournamentPlan plan, Path out) throws IOException, InterruptedException {
        return run(plan, out, Map.of());
    }

    /** Plays the plan's matches but those already {@code done} (by {@link TournamentPlan.Match#name()}). */
    public Outcome run(TournamentPlan plan, Path out, Map<String, MatchRow> done) throws IOException,
            InterruptedException {
        List<TournamentPlan.Match> matches = plan.matches().stream().filter(m -> !done.containsKey(m.name())).toList();
        Files.createDirectories(out.resolve("matches"));
        Files.createDirectories(out.resolve("logs"));
        progress.start(matches.size());
        ExecutorService pool = Executors.newFixedThreadPool(Math.min(jobs, Math.max(1, matches.size())), daemons());
        List<Future<Played>> futures = new ArrayList<>();
        try {
            for (TournamentPlan.Match m : matches) {
                futures.add(pool.submit(() -> play(plan, m, out)));
            }
            List<MatchRow> rows = new ArrayList<>(done.values());
            List<FailedMatch> failures = new ArrayList<>();
            for (Future<Played> f : futures) {
                Played p;
                try {
                    p = f.get();
                } catch (ExecutionException e) {
                    throw new IllegalStateException("a tournament job died: " + e.getCause(), e.getCause());
                }
                if (p instanceof Ok ok) {
                    rows.add(ok.row());
                } else if (p instanceof Failed failed) {
                    failures.add(failed.failure());
                }
            }
            return new Outcome(sorted(plan, rows), failures);
        } finally {
            pool.shutdownNow();
        }
    }

    private Played play(TournamentPlan plan, TournamentPlan.Match m, Path out) throws IOException, InterruptedException {
        String label = m.spec().label();
        Path logDir = out.resolve("logs").resolve(m.name());
        try {
            Files.createDirectories(logDir);
            MatchConfig config = tuning.apply(plan.config(m, logDir));
            MatchResult result = runner.play(config);
            ObjectNode summary = result.summary().deepCopy();
            summary.put("team", label);
            JsonFiles.write(out.resolve("matches").resolve(m.name() + ".json"), summary);
            MatchRow row = MatchRow.of(label, plan.side(), summary);
            progress.ended(label + " seed " + m.seed() + ": " + row.goalsFor() + "-" + row.goalsAgainst(), true);
            return new Ok(row);
        } catch (InterruptedException e) {
            throw e;
        } catch (Exception e) {
            // a match that could not be played says why; anything else is a bug, named by its class
            boolean expected = e instanceof org.smas.match.launch.MatchFailure || e instanceof IOException;
            String reason = expected && e.getMessage() != null ? e.getMessage()
                    : e.getClass().getSimpleName() + (e.getMessage() != null ? ": " + e.getMessage() : "");
            FailedMatch f = new FailedMatch(label, m.seed(), logDir.toAbsolutePath().toString(),
                    reason.lines().findFirst().orElse(reason));
            progress.ended(f.line(), false);
            return new Failed(f);
        }
    }

    /**
     * The matches of the plan that {@code out} already holds the summary of (a run that was stopped, or whose
     * matches failed): {@code --resume} plays only the others. An unreadable summary is played again.
     */
    public static Map<String, MatchRow> alreadyPlayed(TournamentPlan plan, Path out) {
        Map<String, MatchRow> done = new java.util.TreeMap<>();
        for (TournamentPlan.Match m : plan.matches()) {
            Path f = out.resolve("matches").resolve(m.name() + ".json");
            if (Files.isRegularFile(f)) {
                try {
                    ObjectNode s = JsonFiles.readObject(f);
                    if (s.path("seed").asLong() == m.seed() && s.path("team").asText().equals(m.spec().label())) {
                        done.put(m.name(), MatchRow.of(m.spec().label(), plan.side(), s));
                    }
                } catch (IOException e) {
                    // half written when the run stopped: play it again
                }
            }
        }
        return done;
    }

    /** Rows in the plan's team order, then by seed. */
    static List<MatchRow> sorted(TournamentPlan plan, List<MatchRow> rows) {
        List<String> order = plan.teams().stream().map(TeamSpec::label).toList();
        return rows.stream().sorted(Comparator.<MatchRow>comparingInt(r -> order.indexOf(r.team()))
                .thenComparingLong(MatchRow::seed)).toList();
    }

    private static java.util.concurrent.ThreadFactory daemons() {
        AtomicInteger n = new AtomicInteger();
        return r -> {
            Thread t = new Thread(r, "tournament-" + n.incrementAndGet());
            t.setDaemon(true);
            return t;
        };
    }
}
