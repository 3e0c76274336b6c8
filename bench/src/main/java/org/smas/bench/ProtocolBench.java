package org.smas.bench;

import java.util.Collection;
import org.openjdk.jmh.results.RunResult;
import org.openjdk.jmh.runner.RunnerException;
import org.smas.bench.protocol.FrameCodecBenchmark;
import org.smas.protocol.ProtocolException;

/**
 * {@code smas bench protocol [--quick]}: JMH figures for encoding and decoding one full 11-object vision
 * frame (target: under 2 µs each). {@code --quick} shortens the runs for a smoke check.
 */
public final class ProtocolBench {
    private ProtocolBench() {
    }

    public static void main(String[] args) throws RunnerException, ProtocolException {
        Collection<RunResult> results = JmhRun.run("protocol", "JMH: ns per encode and per decode of an 11-object vision frame",
                FrameCodecBenchmark.class, args);
        if (results == null) {
            return;
        }
        boolean quick = JmhRun.isQuick(args);
        String sample = FrameCodecBenchmark.sampleText();
        System.out.println();
        System.out.printf("Vision frame, 11 objects, %d characters:%n", sample.length());
        for (RunResult r : results) {
            String name = r.getParams().getBenchmark();
            String op = name.substring(name.lastIndexOf('.') + 1);
            double score = r.getPrimaryResult().getScore();
            double err = r.getPrimaryResult().getScoreError();
            System.out.printf("  %-12s %8.1f ns/frame  (±%.1f, %s)%n", op, score, err,
                    score < 2000 ? "under the 2 µs target" : "OVER the 2 µs target");
        }
        double[] cpu = FrameCodecBenchmark.cpuNanosPerFrame(quick ? 5 : 10, 100_000);
        System.out.printf("Thread CPU time (best of the rounds; unaffected by other processes' load):%n");
        System.out.printf("  %-12s %8.1f ns/frame%n  %-12s %8.1f ns/frame%n", "encodeFrame", cpu[0], "decodeFrame", cpu[1]);
        double load = java.lang.management.ManagementFactory.getOperatingSystemMXBean().getSystemLoadAverage();
        int cpus = Runtime.getRuntime().availableProcessors();
        if (load > cpus) {
            System.out.printf("Note: load average %.1f on %d CPUs while measuring; the JMH wall-clock figures are inflated.%n",
                    load, cpus);
        }
    }
}
