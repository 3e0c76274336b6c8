package org.smas.bench.protocol;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.infra.Blackhole;
import org.smas.protocol.GameState;
import org.smas.protocol.Message;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.ProtocolCodec;
import org.smas.protocol.ProtocolException;
import org.smas.protocol.SeenObject;
import org.smas.protocol.VisionFrame;

/**
 * Encode and decode of a full vision frame: the ball and ten robots with full-precision positions and
 * headings (like the design's example frame), plus the GM and TK extension pieces.
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.NANOSECONDS)
public class FrameCodecBenchmark {
    private final ProtocolCodec codec = new ProtocolCodec();
    private final StringBuilder out = new StringBuilder(1024);
    private VisionFrame[] frames;
    private String[] texts;
    private int next;

    /** Eight different frames so branch predictors cannot learn one text. */
    @Setup
    public void setUp() {
        SplittableRandom rnd = new SplittableRandom(11);
        frames = new VisionFrame[8];
        texts = new String[frames.length];
        for (int f = 0; f < frames.length; f++) {
            List<SeenObject> objects = new ArrayList<>(11);
            for (int id = ObjectIds.BALL; id <= ObjectIds.EAST_LAST; id++) {
                objects.add(new SeenObject(id, ObjectIds.flagOf(id), (rnd.nextDouble() - 0.5) * 2.6,
                        (rnd.nextDouble() - 0.5) * 1.4, rnd.nextDouble() * 2 * Math.PI));
            }
            frames[f] = new VisionFrame(1000 + f, 1, 2, objects, 1000 + f, 1_765_000_000_000_000L + f,
                    GameState.RUNNING, false);
            texts[f] = codec.encode(frames[f]);
        }
    }

    @Benchmark
    public void encodeFrame(Blackhole bh) {
        out.setLength(0);
        codec.encodeTo(frames[next++ & 7], out);
        bh.consume(out.length());
    }

    @Benchmark
    public Message decodeFrame() throws ProtocolException {
        return codec.decode(texts[next++ & 7]);
    }

    /** A typical frame's text, for the summary. */
    public static String sampleText() {
        FrameCodecBenchmark b = new FrameCodecBenchmark();
        b.setUp();
        return b.texts[0];
    }

    /**
     * Thread CPU time per encode and per decode, in ns, measured in-process after a warm-up: a cross-check
     * that stays meaningful when other processes load the machine (wall-clock JMH figures then inflate).
     */
    public static double[] cpuNanosPerFrame(int rounds, int perRound) throws ProtocolException {
        java.lang.management.ThreadMXBean mx = java.lang.management.ManagementFactory.getThreadMXBean();
        FrameCodecBenchmark b = new FrameCodecBenchmark();
        b.setUp();
        double bestEncode = Double.MAX_VALUE;
        double bestDecode = Double.MAX_VALUE;
        long sink = 0;
        for (int r = 0; r < rounds; r++) {
            long t0 = mx.getCurrentThreadCpuTime();
            for (int i = 0; i < perRound; i++) {
                b.out.setLength(0);
                b.codec.encodeTo(b.frames[i & 7], b.out);
                sink += b.out.length();
            }
            long t1 = mx.getCurrentThreadCpuTime();
            for (int i = 0; i < perRound; i++) {
                sink += b.codec.decode(b.texts[i & 7]).tag();
            }
            long t2 = mx.getCurrentThreadCpuTime();
            bestEncode = Math.min(bestEncode, (t1 - t0) / (double) perRound);
            bestDecode = Math.min(bestDecode, (t2 - t1) / (double) perRound);
        }
        if (sink == 42) {
            System.out.print("");
        }
        return new double[] {bestEncode, bestDecode};
    }
}
