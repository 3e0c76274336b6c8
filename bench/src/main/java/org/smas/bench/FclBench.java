package org.smas.bench;

import java.util.Collection;

import org.openjdk.jmh.results.RunResult;
import org.openjdk.jmh.runner.RunnerException;
import org.smas.bench.fcl.CpuTimeProbe;
import org.smas.bench.fcl.FuzzyEvaluationBenchmark;

/**
 * {@code smas bench fcl [--quick]}: JMH ns per fuzzy evaluation of both bundled rule files, exact and
 * jFuzzyLogic-compatible COG (target: at most 500 ns per exact evaluation; jFuzzyLogic itself
 * measured 60–85 µs per evaluation on these machines).
 */
public final class FclBench {
    private static final double TARGET_NS = 500;
    private static final double JFUZZYLOGIC_NS = 60_000;

    private FclBench() {
    }

    public static void main(String[] args) throws RunnerException {
        Collection<RunResult> results = JmhRun.run("fcl", "JMH: ns per evaluation of AngleControl and avoidCollision, exact and jfl COG",
                FuzzyEvaluationBenchmark.class, args);
        if (results == null) {
            return;
        }
        boolean quick = JmhRun.isQuick(args);
        double load = java.lang.management.ManagementFactory.getOperatingSystemMXBean().getSystemLoadAverage();
        int cores = Runtime.getRuntime().availableProcessors();
        System.out.println();
        System.out.printf("Fuzzy evaluation (2 inputs set, evaluate, all outputs read); load average %.1f on %d cores%n",
                load, cores);
        System.out.println("  system          mode   JMH wall ns/eval       thread CPU ns/eval   vs jFuzzyLogic (~60 µs)");
        for (RunResult r : results) {
            String system = r.getParams().getParam("system");
            String mode = r.getParams().getParam("mode");
            double score = r.getPrimaryResult().getScore();
            double err = r.getPrimaryResult().getScoreError();
            double cpu = CpuTimeProbe.nanosPerEvaluation(system, mode, quick ? 100_000 : 300_000);
            String verdict = !mode.equals("EXACT") ? ""
                    : "  500 ns target: wall " + (score <= TARGET_NS ? "met" : "missed") + ", CPU "
                            + (cpu <= TARGET_NS ? "met" : "missed");
            System.out.printf("  %-15s %-5s %9.1f (±%7.1f)   %9.1f           %4.0fx / %4.0fx%s%n", system, mode, score,
                    err, cpu, JFUZZYLOGIC_NS / score, JFUZZYLOGIC_NS / cpu, verdict);
        }
        if (load > cores) {
            System.out.println("  (the machine was busy: wall-clock figures include time spent waiting for a core)");
        }
    }
}
