package org.smas.rcs;

import java.io.PrintStream;
import java.util.concurrent.atomic.AtomicLong;

import org.HdrHistogram.Histogram;

/**
 * What one RCS measured: the decision time of every frame (HdrHistogram, µs) and counters of what happened
 * to frames. The histogram is written by the decision thread only; {@link #print} may run on any thread at
 * exit and takes a copy under the lock.
 */
public final class DecisionStats {
    private final Histogram decisionMicros = new Histogram(60_000_000L, 3);
    private final AtomicLong frames = new AtomicLong();
    private final AtomicLong actions = new AtomicLong();
    private final AtomicLong answerTimeouts = new AtomicLong();
    private final AtomicLong unanswered = new AtomicLong();
    private final AtomicLong skipped = new AtomicLong();
    private final AtomicLong instructions = new AtomicLong();
    private final AtomicLong reconnects = new AtomicLong();
    private volatile long passOrders;
    private volatile long passesKicked;
    private volatile long catches;

    synchronized void recordDecision(long micros) {
        decisionMicros.recordValue(Math.max(0, Math.min(micros, decisionMicros.getHighestTrackableValue())));
    }

    void frameSeen() {
        frames.incrementAndGet();
    }

    void actionSent() {
        actions.incrementAndGet();
    }

    /** A lockstep frame decided without the coach's answer after the timeout. */
    void answerTimedOut() {
        answerTimeouts.incrementAndGet();
    }

    /** A frame decided without an answer because a newer frame came first. */
    void decidedUnanswered() {
        unanswered.incrementAndGet();
    }

    /** A frame not decided at all (stale in real time, or no instruction in sequential mode). */
    void frameSkipped() {
        skipped.incrementAndGet();
    }

    void instructionReceived() {
        instructions.incrementAndGet();
    }

    void reconnected() {
        reconnects.incrementAndGet();
    }

    /** The brain's pass counters, copied after each decision. */
    void playCounters(long passOrders, long passesKicked, long catches) {
        if (passOrders != this.passOrders || passesKicked != this.passesKicked || catches != this.catches) {
            this.passOrders = passOrders;
            this.passesKicked = passesKicked;
            this.catches = catches;
        }
    }

    public long passOrders() {
        return passOrders;
    }

    public long passesKicked() {
        return passesKicked;
    }

    public long catches() {
        return catches;
    }

    public long frames() {
        return frames.get();
    }

    public long actions() {
        return actions.get();
    }

    public long answerTimeouts() {
        return answerTimeouts.get();
    }

    public long skipped() {
        return skipped.get();
    }

    public long unanswered() {
        return unanswered.get();
    }

    public long instructions() {
        return instructions.get();
    }

    public long reconnects() {
        return reconnects.get();
    }

    /** A copy of the decision-time histogram (µs). */
    public synchronized Histogram decisionHistogram() {
        return decisionMicros.copy();
    }

    /** Human summary, one block. */
    public void print(PrintStream out, String who) {
        Histogram h = decisionHistogram();
        out.printf("%s: frames %d, actions %d, instructions %d, skipped %d, answer timeouts %d, unanswered %d,"
                        + " reconnects %d%n", who, frames(), actions(), instructions(), skipped(), answerTimeouts(),
                unanswered(), reconnects());
        out.printf("%s: pass orders %d, passes kicked %d, passes caught %d%n", who, passOrders, passesKicked, catches);
        if (h.getTotalCount() == 0) {
            out.printf("%s: no decisions%n", who);
            return;
        }
        out.printf("%s: decision time µs: mean %.1f, p50 %d, p90 %d, p99 %d, p99.9 %d, max %d (n=%d)%n", who,
                h.getMean(), h.getValueAtPercentile(50), h.getValueAtPercentile(90), h.getValueAtPercentile(99),
                h.getValueAtPercentile(99.9), h.getMaxValue(), h.getTotalCount());
    }
}
