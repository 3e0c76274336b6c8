package org.smas.fcl;

import static org.assertj.core.api.Assertions.assertThat;

import java.lang.management.ManagementFactory;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;

import org.junit.jupiter.api.Test;

/** One loaded file shared by five threads; the index API allocates nothing per evaluation. */
class SharingTest {

    private static double[] sweep(CompiledBlock b, CogMode mode, long seed) {
        FuzzyEvaluator e = b.newEvaluator(mode);
        java.util.SplittableRandom r = new java.util.SplittableRandom(seed);
        double[] out = new double[20_000];
        for (int i = 0; i < out.length; i += b.outputs().size()) {
            e.setInput(0, r.nextDouble(0, 25));
            e.setInput(1, r.nextDouble(0, 360));
            e.evaluate();
            for (int o = 0; o < b.outputs().size(); o++) {
                out[i + o] = e.output(o);
            }
        }
        return out;
    }

    @Test
    void fiveThreadsShareOneSystemSafely() throws Exception {
        CompiledBlock b = RuleFiles.bundled(RuleFiles.AVOID_COLLISION).block("avoidCollision");
        ExecutorService pool = Executors.newFixedThreadPool(5);
        try {
            for (CogMode mode : CogMode.values()) {
                List<Future<double[]>> futures = new ArrayList<>();
                for (int t = 0; t < 5; t++) {
                    long seed = t;
                    futures.add(pool.submit(() -> sweep(b, mode, seed)));
                }
                for (int t = 0; t < 5; t++) {
                    assertThat(futures.get(t).get()).containsExactly(sweep(b, mode, t));
                }
            }
        } finally {
            pool.shutdownNow();
        }
    }

    @Test
    void evaluationAllocatesNothing() {
        java.lang.management.ThreadMXBean mx = ManagementFactory.getThreadMXBean();
        if (!(mx instanceof com.sun.management.ThreadMXBean sun) || !sun.isThreadAllocatedMemorySupported()) {
            return; // cannot measure on this JVM
        }
        for (String file : List.of(RuleFiles.BALL_PASSING, RuleFiles.AVOID_COLLISION)) {
            for (CogMode mode : CogMode.values()) {
                CompiledBlock b = RuleFiles.bundled(file).firstBlock();
                FuzzyEvaluator e = b.newEvaluator(mode);
                double sink = 0;
                for (int round = 0; round < 2; round++) {
                    long before = sun.getThreadAllocatedBytes(Thread.currentThread().getId());
                    for (int i = 0; i < 20_000; i++) {
                        e.setInput(0, (i % 97) * 0.25);
                        e.setInput(1, (i % 89) * 2.5);
                        e.evaluate();
                        sink += e.output(0);
                    }
                    long allocated = sun.getThreadAllocatedBytes(Thread.currentThread().getId()) - before;
                    if (round == 1) {
                        assertThat(allocated).as("%s %s bytes for 20000 evaluations", file, mode)
                                .isLessThan(4096);
                    }
                }
                assertThat(sink).isFinite();
            }
        }
    }

    @Test
    void bundledFilesLoadFromADirectoryToo() {
        FuzzySystem fromDir = RuleFiles.load(ReferenceData.fis(), RuleFiles.BALL_PASSING);
        FuzzySystem bundled = RuleFiles.load(null, RuleFiles.BALL_PASSING);
        assertThat(fromDir.fileName()).endsWith("ballPassing.fcl").contains("testdata");
        assertThat(bundled.block("AngleControl").inputs()).extracting(InputVariable::name)
                .containsExactly("distance", "angle");
        assertThat(RuleFiles.bundled(RuleFiles.AVOID_COLLISION).block("avoidCollision").outputs())
                .extracting(OutputVariable::name).containsExactly("turn", "speed");
        assertThat(FuzzySystem.fromResource("/fcl/avoidCollision.fcl").blocks()).hasSize(1);
        assertThat(bundled.firstBlock().warnings()).isEmpty();
        assertThat(RuleFiles.bundled(RuleFiles.AVOID_COLLISION).firstBlock().warnings()).isEmpty();
    }
}
