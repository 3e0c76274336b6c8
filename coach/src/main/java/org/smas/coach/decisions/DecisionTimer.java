package org.smas.coach.decisions;

import org.HdrHistogram.Histogram;
import org.HdrHistogram.SynchronizedHistogram;

/**
 * Per-frame decision time of the coach, in nanoseconds (from a frame's arrival on the decision thread to its
 * instructions being queued). Recorded on the decision thread, read by anyone.
 */
public final class DecisionTimer {

    /** Longest time recorded exactly: 10 s; longer ones are clamped. */
    private static final long HIGHEST_NANOS = 10_000_000_000L;

    private final SynchronizedHistogram histogram = new SynchronizedHistogram(HIGHEST_NANOS, 3);

    public void record(long nanos) {
        histogram.recordValue(Math.max(0, Math.min(nanos, HIGHEST_NANOS)));
    }

    /** A consistent copy of what was recorded so far. */
    public Histogram snapshot() {
        return histogram.copy();
    }
}
