package org.smas.bench;

import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.smas.sim.EngineSettings;
import org.smas.sim.MatchEngine;
import org.smas.sim.play.MatchSetup;
import org.smas.sim.play.TeamKind;
import org.smas.sim.team.TeamRoster;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/**
 * {@code smas bench sim}: full baseline-vs-DMod matches headless and in-process on one thread (ten brains
 * each tick, the engine as the simulator runs it, no network): ticks per wall second and simulated seconds per
 * wall second; then goals per match over many seeds.
 */
@Command(name = "smas bench sim", mixinStandardHelpOptions = true,
        description = "Headless in-process baseline-vs-DMod matches: speed and goals per match.")
public final class SimBench implements Callable<Integer> {
    /** TeamBots 2.0e stepping headless with ten built-in players (DESIGN.md §3.5, measured on TeamBots itself). */
    private static final double TEAMBOTS_STEPS_PER_SECOND = 18_700;

    @Option(names = "--minutes", defaultValue = "60", description = "length of the timed matches (default ${DEFAULT-VALUE})")
    double minutes;

    @Option(names = "--runs", defaultValue = "3", description = "timed matches after the warm-up (default ${DEFAULT-VALUE})")
    int runs;

    @Option(names = "--warmup", defaultValue = "1", description = "untimed warm-up matches (default ${DEFAULT-VALUE})")
    int warmup;

    @Option(names = "--seeds", defaultValue = "20", description = "matches for goals per match (default ${DEFAULT-VALUE})")
    int seeds;

    @Option(names = "--goal-minutes", defaultValue = "10", description = "length of those matches (default ${DEFAULT-VALUE})")
    double goalMinutes;

    public static void main(String[] args) {
        int rc = new CommandLine(new SimBench()).execute(args);
        if (rc != 0) {
            System.exit(rc);
        }
    }

    @Override
    public Integer call() {
        System.out.printf(Locale.ROOT, "sim: %s-minute baseline (west) vs DMod (east), 25 ms ticks, one thread%n", fmt(minutes));
        for (int i = 0; i < warmup; i++) {
            play(1000 + i, minutes);
        }
        double best = 0;
        double sum = 0;
        double cpuSum = 0;
        ThreadMXBean cpu = ManagementFactory.getThreadMXBean();
        for (int i = 0; i < runs; i++) {
            long cpuBefore = cpu.getCurrentThreadCpuTime();
            MatchEngine e = play(1 + i, minutes);
            double cpuSeconds = (cpu.getCurrentThreadCpuTime() - cpuBefore) / 1e9;
            double wall = e.wallNanos() / 1e9;
            double tps = e.match().tick() / wall;
            best = Math.max(best, tps);
            sum += tps;
            cpuSum += e.match().tick() / cpuSeconds;
            System.out.printf(Locale.ROOT, "  run %d (seed %d): %d ticks in %.2f s wall (%.2f s cpu) = %,.0f ticks/s, "
                            + "%.0f simulated s per wall s, score %d-%d%n",
                    i + 1, 1 + i, e.match().tick(), wall, cpuSeconds, tps, tps * e.match().setup().dt(),
                    e.match().scoreWest(), e.match().scoreEast());
        }
        if (runs > 0) {
            double mean = sum / runs;
            double cpuMean = cpuSum / runs;
            System.out.printf(Locale.ROOT, "  mean %,.0f ticks/s (best %,.0f) = %.0f simulated s per wall s; %.1f x TeamBots' %,.0f steps/s; "
                            + "a 60-minute match (144,000 ticks) takes %.2f s%n",
                    mean, best, mean * 0.025, mean / TEAMBOTS_STEPS_PER_SECOND, TEAMBOTS_STEPS_PER_SECOND, 144_000 / mean);
            System.out.printf(Locale.ROOT, "  per cpu second of the match thread: %,.0f ticks (%.2f s cpu per 60-minute match)"
                    + " — the figure to trust on a loaded machine%n", cpuMean, 144_000 / cpuMean);
        }
        if (seeds > 0) {
            goals();
        }
        return 0;
    }

    private void goals() {
        System.out.printf(Locale.ROOT, "goals per %s-minute match over %d seeds:%n", fmt(goalMinutes), seeds);
        int west = 0;
        int east = 0;
        int bothScored = 0;
        int goalless = 0;
        int min = Integer.MAX_VALUE;
        int max = 0;
        StringBuilder scores = new StringBuilder();
        for (int s = 1; s <= seeds; s++) {
            MatchEngine e = play(s, goalMinutes);
            int w = e.match().scoreWest();
            int o = e.match().scoreEast();
            west += w;
            east += o;
            bothScored += w > 0 && o > 0 ? 1 : 0;
            goalless += w + o == 0 ? 1 : 0;
            min = Math.min(min, w + o);
            max = Math.max(max, w + o);
            scores.append(s == 1 ? "" : ", ").append(w).append('-').append(o);
        }
        System.out.println("  scores (baseline-DMod): " + scores);
        System.out.printf(Locale.ROOT, "  mean goals per match %.2f (baseline %.2f, DMod %.2f), min %d, max %d; "
                        + "both sides scored in %d of %d, goalless %d%n",
                (west + east) / (double) seeds, west / (double) seeds, east / (double) seeds, min, max, bothScored, seeds,
                goalless);
    }

    private static MatchEngine play(long seed, double minutes) {
        MatchSetup setup = MatchSetup.of(seed, minutes, TeamKind.BASELINE, TeamKind.DMOD);
        EngineSettings settings = EngineSettings.inProcess(setup);
        MatchEngine engine = new MatchEngine(settings, TeamRoster.of(settings.setup(), null));
        engine.run();
        return engine;
    }

    private static String fmt(double v) {
        return v == Math.rint(v) ? Long.toString((long) v) : Double.toString(v);
    }
}
