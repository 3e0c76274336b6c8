package org.smas.sim.net;

import java.net.InetSocketAddress;
import java.util.concurrent.ConcurrentLinkedQueue;
import java.util.concurrent.atomic.AtomicLong;
import java.util.concurrent.atomic.LongAdder;
import org.smas.protocol.CoachInstruction;
import org.smas.protocol.InstructionCopy;
import org.smas.protocol.Message;
import org.smas.transport.MessageHandler;

/**
 * Where the coach's instruction copies arrive ({@code IC}, docs/PROTOCOL.md 3.10): admitted by the
 * {@link CopyGate} (none in-process), queued in arrival order for the match thread, which takes them with
 * {@link #drain} and learns, per copy, the tick of the frame it answers. In lockstep the engine waits for the copy
 * of every frame like for the robots' actions — once a coach has sent one (an older coach sends none and is not
 * waited for). A copy never changes the physics.
 *
 * <p>{@link #onMessage} runs on the transport thread; {@link #frameSent} and {@link #drain} on the match thread.
 */
public final class InstructionIntake implements MessageHandler {
    private static final int RING = 1024;

    /** What {@link #drain} hands over: the instruction and the tick of the running frame it answers, else −1. */
    @FunctionalInterface
    public interface Sink {
        void accept(CoachInstruction instruction, long frameTick);
    }

    private final FrameTimes frameTimes;
    private final ConcurrentLinkedQueue<CoachInstruction> arrived = new ConcurrentLinkedQueue<>();
    private final AtomicLong answered = new AtomicLong(-1);
    private final LongAdder accepted = new LongAdder();
    private final LongAdder unknownFrame = new LongAdder();
    private volatile boolean coachHeard;
    private volatile CopyGate gate;
    private volatile Runnable onCopy = () -> { };
    // match thread only: frame tag → tick of a running frame (−1: sent while not running)
    private final long[] ringTag = new long[RING];
    private final long[] ringTick = new long[RING];

    public InstructionIntake(FrameTimes frameTimes) {
        this.frameTimes = frameTimes;
        java.util.Arrays.fill(ringTag, -1);
    }

    /** Admits only what the gate admits (default: every copy, as in-process). */
    public void guardWith(CopyGate g) {
        this.gate = g;
    }

    public CopyGate gate() {
        return gate;
    }

    /** Called after every accepted copy (the lockstep clock wakes up on it). */
    public void onCopy(Runnable r) {
        this.onCopy = r;
    }

    @Override
    public void onMessage(Message m, InetSocketAddress sender) {
        if (!(m instanceof InstructionCopy c)) {
            return;
        }
        CopyGate g = gate;
        if (g != null && !g.admits(c, sender)) {
            return;
        }
        if (c.frameTag() > frameTimes.latestTag()) {
            unknownFrame.increment(); // answers a frame never sent
            return;
        }
        arrived.add(c.instruction());
        answered.accumulateAndGet(c.frameTag(), Math::max);
        accepted.increment();
        coachHeard = true;
        onCopy.run();
    }

    /** A frame went out (match thread): {@code running} frames are the ones whose copies go on the record. */
    public void frameSent(long tag, long tick, boolean running) {
        int i = (int) (tag & (RING - 1));
        ringTag[i] = tag;
        ringTick[i] = running ? tick : -1;
    }

    /** Whether the lockstep clock may go on: no coach has sent copies, or its copy of this frame is in. */
    public boolean answered(long frameTag) {
        return !coachHeard || answered.get() >= frameTag;
    }

    /** Hands over every copy that arrived since the last call, in arrival order (match thread). */
    public void drain(Sink sink) {
        CoachInstruction c;
        while ((c = arrived.poll()) != null) {
            int i = (int) (c.frameTag() & (RING - 1));
            sink.accept(c, ringTag[i] == c.frameTag() ? ringTick[i] : -1);
        }
    }

    /** Copies taken. */
    public long accepted() {
        return accepted.sum();
    }

    /** Copies refused because they answer a frame never sent. */
    public long unknownFrame() {
        return unknownFrame.sum();
    }
}
