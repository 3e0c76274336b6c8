package org.smas.bench.auth;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.openjdk.jmh.annotations.Benchmark;
import org.openjdk.jmh.annotations.BenchmarkMode;
import org.openjdk.jmh.annotations.Mode;
import org.openjdk.jmh.annotations.OutputTimeUnit;
import org.openjdk.jmh.annotations.Scope;
import org.openjdk.jmh.annotations.Setup;
import org.openjdk.jmh.annotations.State;
import org.openjdk.jmh.infra.Blackhole;
import org.smas.auth.Session;
import org.smas.auth.SessionFollower;
import org.smas.auth.SessionSigner;
import org.smas.auth.TeamSecret;
import org.smas.protocol.GameState;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.ProtocolCodec;
import org.smas.protocol.ProtocolException;
import org.smas.protocol.SeenObject;
import org.smas.protocol.VisionFrame;

/**
 * The frame path's cost of authentication: the simulator signs each frame once (one HMAC over its encoded bytes,
 * whatever the number of subscribers: they all get the same bytes), and every subscriber verifies it: one HMAC over
 * the datagram's bytes before its {@code FA} piece, as they arrived (or, as before, re-encoding the decoded frame to
 * its canonical text and one HMAC). For comparison the encode and the decode that every frame costs anyway.
 */
@State(Scope.Thread)
@BenchmarkMode(Mode.AverageTime)
@OutputTimeUnit(TimeUnit.NANOSECONDS)
public class FrameAuthBenchmark {
    private static final TeamSecret SECRET = TeamSecret.of("bench-team-secret");
    private final ProtocolCodec codec = new ProtocolCodec();
    private SessionSigner signer;
    private SessionFollower follower;
    private VisionFrame plain;
    private byte[] plainBytes;
    private String plainText;
    private String signedText;
    private long tag;

    @Setup
    public void setUp() {
        Session session = new Session(1_765_540_000_000L, "00112233445566778899aabbccddeeff");
        signer = new SessionSigner(SECRET, session);
        follower = new SessionFollower(SECRET);
        plain = frame(1200);
        plainBytes = codec.encodeBytes(plain);
        plainText = codec.encode(plain);
        signedText = new String(signer.sign(plainBytes), java.nio.charset.StandardCharsets.US_ASCII);
    }

    /** An 11-object frame as the simulator sends it in a match. */
    static VisionFrame frame(long tag) {
        List<SeenObject> objects = new ArrayList<>();
        for (int id = ObjectIds.BALL; id <= ObjectIds.EAST_LAST; id++) {
            objects.add(new SeenObject(id, ObjectIds.flagOf(id), -1.2 + 0.2137 * (id - 5) + tag * 1e-4,
                    0.4 - 0.0731 * (id - 5), 0.18556932891554936 * (id - 4)));
        }
        return new VisionFrame(tag, 1, 0, objects, tag, 1_765_540_000_123_456L, GameState.RUNNING, false);
    }

    /** The simulator: sign one encoded frame (once per frame, for all subscribers). */
    @Benchmark
    public void sign(Blackhole bh) {
        bh.consume(signer.sign(plainBytes));
    }

    /** A subscriber: verify one decoded, freshly signed frame (sign + verify; subtract {@link #sign}). */
    @Benchmark
    public void signAndVerify(Blackhole bh) {
        bh.consume(follower.verify(signer.sign(frame(++tag))));
    }

    /** A subscriber: verify one freshly signed frame over its bytes as received (sign + verify; subtract {@link #sign}). */
    @Benchmark
    public void signAndVerifyBytes(Blackhole bh) throws ProtocolException {
        byte[] wire = signer.sign(codec.encodeBytes(frame(++tag)));
        bh.consume(follower.verify((VisionFrame) codec.decode(wire, 0, wire.length), wire, wire.length));
    }

    /** Encode + decode of an unsigned frame: the frame path's codec cost without a secret. */
    @Benchmark
    public void codecUnsigned(Blackhole bh) throws ProtocolException {
        bh.consume(codec.encodeBytes(plain));
        bh.consume(codec.decode(plainText));
    }

    /**
     * Best-of-{@code rounds} thread CPU time per frame of: signing (simulator, once per frame); verifying at each
     * subscriber over the received bytes (what a {@code VisionClient} does); verifying by re-encoding the decoded
     * frame (the way before); encode + decode of the unsigned frame; over {@code n} frames per round.
     */
    public static double[] cpuNanosPerFrame(int rounds, int n) {
        java.lang.management.ThreadMXBean mx = java.lang.management.ManagementFactory.getThreadMXBean();
        FrameAuthBenchmark b = new FrameAuthBenchmark();
        b.setUp();
        SessionFollower again = new SessionFollower(SECRET);
        double[] best = {Double.MAX_VALUE, Double.MAX_VALUE, Double.MAX_VALUE, Double.MAX_VALUE};
        VisionFrame[] frames = new VisionFrame[n];
        byte[][] encoded = new byte[n][];
        byte[][] wire = new byte[n][];
        VisionFrame[] received = new VisionFrame[n];
        long sink = 0;
        try {
            for (int r = 0; r < rounds; r++) {
                for (int i = 0; i < n; i++) {
                    frames[i] = frame(++b.tag);
                    encoded[i] = b.codec.encodeBytes(frames[i]);
                }
                long t0 = mx.getCurrentThreadCpuTime();
                for (int i = 0; i < n; i++) {
                    wire[i] = b.signer.sign(encoded[i]);
                }
                long t1 = mx.getCurrentThreadCpuTime();
                for (int i = 0; i < n; i++) {
                    received[i] = (VisionFrame) b.codec.decode(wire[i], 0, wire[i].length);
                }
                long t2 = mx.getCurrentThreadCpuTime();
                for (int i = 0; i < n; i++) {
                    sink += b.follower.verify(received[i], wire[i], wire[i].length).ordinal();
                }
                long t3 = mx.getCurrentThreadCpuTime();
                for (int i = 0; i < n; i++) {
                    sink += again.verify(received[i]).ordinal();
                }
                long t4 = mx.getCurrentThreadCpuTime();
                for (int i = 0; i < n; i++) {
                    sink += b.codec.decode(b.codec.encode(frames[i])).tag();
                }
                long t5 = mx.getCurrentThreadCpuTime();
                best[0] = Math.min(best[0], (t1 - t0) / (double) n);
                best[1] = Math.min(best[1], (t3 - t2) / (double) n);
                best[2] = Math.min(best[2], (t4 - t3) / (double) n);
                best[3] = Math.min(best[3], (t5 - t4) / (double) n);
            }
        } catch (ProtocolException e) {
            throw new IllegalStateException(e);
        }
        if (sink == 42) {
            System.out.print("");
        }
        return best;
    }

    /** The signed frame's text and the plain one's length, for the report. */
    public static String[] sampleTexts() {
        FrameAuthBenchmark b = new FrameAuthBenchmark();
        b.setUp();
        return new String[] {new String(b.plainBytes, java.nio.charset.StandardCharsets.US_ASCII), b.signedText};
    }
}
