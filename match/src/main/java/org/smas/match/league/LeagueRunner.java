package org.smas.match.league;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import org.smas.match.tournament.Progress;

/**
 * Plays a plan's fixtures {@code jobs} at a time and writes each outcome to {@code OUT/matches/} as it ends
 * (logs under {@code OUT/logs/<match>/}). A fixture that fails is recorded with its reason; the others go on.
 * The results come back in the plan's order, whatever order the matches ended in.
 */
final class LeagueRunner {
    private final LeagueMatches matches;
    private final int jobs;
    private final Progress progress;

    LeagueRunner(LeagueMatches matches, int jobs, Progress progress) {
        if (jobs < 1) {
            throw new IllegalArgumentException("--jobs must be at least 1, not " + jobs);
        }
        this.matches = matches;
        this.jobs = jobs;
        this.progress = progress;
    }

    LeagueResults run(LeaguePlan plan, Path out) throws IOException, InterruptedException {
        List<Fixture> fixtures = plan.fixtures();
        Files.createDirectories(out.resolve(LeagueResults.MATCHES));
        progress.start(fixtures.size());
        ExecutorService pool = Executors.newFixedThreadPool(Math.min(jobs, Math.max(1, fixtures.size())), r -> {
            Thread t = new Thread(r, "league");
            t.setDaemon(true);
            return t;
        });
        try {
            List<Future<Object>> futures = new ArrayList<>();
            for (Fixture f : fixtures) {
                futures.add(pool.submit(() -> play(f, out)));
            }
            List<Played> played = new ArrayList<>();
            List<Failure> failures = new ArrayList<>();
            for (Future<Object> future : futures) {
                Object o;
                try {
                    o = future.get();
                } catch (ExecutionException e) {
                    throw new IllegalStateException("a league job died: " + e.getCause(), e.getCause());
                }
                if (o instanceof Played p) {
                    played.add(p);
                } else {
                    failures.add((Failure) o);
                }
            }
            LeagueResults.writeFailures(out, failures);
            return new LeagueResults(plan, played, failures);
        } finally {
            pool.shutdownNow();
        }
    }

    /** A {@link Played} or a {@link Failure}. */
    private Object play(Fixture f, Path out) throws IOException, InterruptedException {
        Path logDir = out.resolve("logs").resolve(f.name());
        try {
            Files.createDirectories(logDir);
            Played p = new Played(f, matches.play(f, logDir));
            LeagueResults.write(out, p);
            progress.ended(f.pair() + " seed " + f.seed() + ": " + p.outcome().score(), true);
            return p;
        } catch (InterruptedException e) {
            throw e;
        } catch (Exception e) {
            String reason = e.getMessage() == null ? e.toString() : e.getMessage();
            progress.ended(f.pair() + " seed " + f.seed() + " failed: " + reason, false);
            return new Failure(f, reason);
        }
    }
}
