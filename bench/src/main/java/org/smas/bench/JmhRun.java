package org.smas.bench;

import java.util.Collection;
import org.openjdk.jmh.results.RunResult;
import org.openjdk.jmh.runner.Runner;
import org.openjdk.jmh.runner.RunnerException;
import org.openjdk.jmh.runner.options.Options;
import org.openjdk.jmh.runner.options.OptionsBuilder;
import org.openjdk.jmh.runner.options.TimeValue;

/**
 * The short JMH run every micro-benchmark of {@code smas bench} shares: 1 fork, 3×1 s warm-up, 5×1 s
 * measurement ({@code --quick}: 1 + 2 iterations), and its command line ({@code --help}, {@code --quick}).
 */
final class JmhRun {
    private JmhRun() {
    }

    /** Whether {@code --quick} was given. */
    static boolean isQuick(String[] args) {
        return java.util.Arrays.asList(args).contains("--quick");
    }

    /**
     * Runs the benchmarks of {@code benchmark}; returns {@code null} when only help was asked for. An unknown
     * option exits with code 2.
     */
    static Collection<RunResult> run(String name, String description, Class<?> benchmark, String[] args)
            throws RunnerException {
        boolean quick = false;
        for (String a : args) {
            if (a.equals("--help") || a.equals("-h")) {
                System.out.println("Usage: smas bench " + name + " [--quick]");
                System.out.println(description + " (1 fork, 3x1 s warm-up, 5x1 s; --quick: 1 + 2 iterations).");
                return null;
            } else if (a.equals("--quick")) {
                quick = true;
            } else {
                System.err.println("smas bench " + name + ": unknown option " + a);
                System.exit(2);
            }
        }
        Options opts = new OptionsBuilder()
                .include(benchmark.getName() + "\\.")
                .forks(1)
                .warmupIterations(quick ? 1 : 3)
                .warmupTime(TimeValue.seconds(1))
                .measurementIterations(quick ? 2 : 5)
                .measurementTime(TimeValue.seconds(1))
                .shouldFailOnError(true)
                .build();
        return new Runner(opts).run();
    }
}
