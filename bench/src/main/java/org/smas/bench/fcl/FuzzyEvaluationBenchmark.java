package org.smas.bench.fcl;

import java.util.SplittableRandom;
import java.util.concurrent.TimeUnit;

import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Level;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Param;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.smas.fcl.CogMode;
import org.smas.fcl.CompiledBlock;
import org.smas.fcl.FuzzyEvaluator;
import org.smas.fcl.RuleFiles;

/**
 * One fuzzy evaluation of a bundled rule file through the index API: two inputs set, evaluate,
 * every output read. Inputs cycle through 4096 seeded random points over the reference grids
 * (distance 0..25, angle 0..180 or 0..360), so branches and active rules vary as in play.
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.NANOSECONDS)
public class FuzzyEvaluationBenchmark {
    private static final int POINTS = 4096;

    @Param({"ballPassing", "avoidCollision"})
    public String system;

    @Param({"EXACT", "JFL"})
    public CogMode mode;

    private FuzzyEvaluator evaluator;
    private int outputs;
    private final double[] distance = new double[POINTS];
    private final double[] angle = new double[POINTS];
    private int next;

    @Setup(Level.Trial)
    public void setUp() {
        CompiledBlock block = RuleFiles.bundled(system + ".fcl").firstBlock();
        evaluator = block.newEvaluator(mode);
        outputs = block.outputs().size();
        SplittableRandom random = new SplittableRandom(61131);
        double maxAngle = system.equals("ballPassing") ? 180 : 360;
        double maxDistance = system.equals("ballPassing") ? 20 : 25;
        for (int i = 0; i < POINTS; i++) {
            distance[i] = random.nextDouble(0, maxDistance);
            angle[i] = random.nextDouble(0, maxAngle);
        }
    }

    @Benchmark
    public double evaluate() {
        int i = next;
        next = (i + 1) & (POINTS - 1);
        FuzzyEvaluator e = evaluator;
        e.setInput(0, distance[i]);
        e.setInput(1, angle[i]);
        e.evaluate();
        double sum = e.output(0);
        for (int o = 1; o < outputs; o++) {
            sum += e.output(o);
        }
        return sum;
    }
}
