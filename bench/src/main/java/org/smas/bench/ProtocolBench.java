package org.smas.bench;

import java.util.Collection;
import org.openjdk.jmh.results.RunResult;
import org.openjdk.jmh.runner.Runner;
import org.openjdk.jmh.runner.RunnerException;
import org.openjdk.jmh.runner.options.Options;
import org.openjdk.jmh.runner.options.OptionsBuilder;
import org.openjdk.jmh.runner.options.TimeValue;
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
        boolean quick = false;
        for (String a : args) {
            if (a.equals("--help") || a.equals("-h")) {
                System.out.println("Usage: smas bench protocol [--quick]");
                System.out.println("JMH: ns per encode and per decode of an 11-object vision frame (1 fork, 3x1 s warm-up, 5x1 s).");
                return;
            } else if (a.equals("--quick")) {
                quick = true;
            } else {
                System.err.println("smas bench protocol: unknown option " + a);
                System.exit(2);
            }
        }
        Options opts = new OptionsBuilder()
                .include(FrameCodecBenchmark.class.getName() + "\\.")
                .forks(1)
                .warmupIterations(quick ? 1 : 3)
                .warmupTime(TimeValue.seconds(1))
                .measurementIterations(quick ? 2 : 5)
                .measurementTime(TimeValue.seconds(1))
                .shouldFailOnError(true)
                .build();
        Collection<RunResult> results = new Runner(opts).run();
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
