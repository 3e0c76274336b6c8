package org.smas.bench.fcl;

import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;

/**
 * Thread CPU time per evaluation, next to JMH's wall-clock figure: on a shared machine the
 * wall clock also counts the time the thread waited for a core, CPU time does not.
 */
public final class CpuTimeProbe {
    private CpuTimeProbe() {
    }

    /** CPU ns per evaluation (best of 5 rounds of {@code perRound} evaluations after as many for warm-up), or NaN if unsupported. */
    public static double nanosPerEvaluation(String system, String mode, int perRound) {
        ThreadMXBean mx = ManagementFactory.getThreadMXBean();
        if (!mx.isCurrentThreadCpuTimeSupported()) {
            return Double.NaN;
        }
        FuzzyEvaluationBenchmark b = new FuzzyEvaluationBenchmark();
        b.system = system;
        b.mode = org.smas.fcl.CogMode.valueOf(mode);
        b.setUp();
        double sink = 0;
        for (int i = 0; i < perRound; i++) { // warm-up
            sink += b.evaluate();
        }
        double best = Double.POSITIVE_INFINITY;
        for (int round = 0; round < 5; round++) {
            long t0 = mx.getCurrentThreadCpuTime();
            for (int i = 0; i < perRound; i++) {
                sink += b.evaluate();
            }
            long t1 = mx.getCurrentThreadCpuTime();
            best = Math.min(best, (t1 - t0) / (double) perRound);
        }
        if (sink == 42.4242) {
            System.out.print(""); // keeps the loop's result alive
        }
        return best;
    }
}
