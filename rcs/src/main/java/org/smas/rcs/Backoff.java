package org.smas.rcs;

import java.time.Duration;

/** Exponential reconnect delay: doubles from the minimum up to the maximum, back to the minimum on success. */
final class Backoff {
    private final long minNanos;
    private final long maxNanos;
    private long next;

    Backoff(Duration min, Duration max) {
        this.minNanos = Math.max(1, min.toNanos());
        this.maxNanos = Math.max(minNanos, max.toNanos());
        this.next = minNanos;
    }

    /** The delay before the next attempt; doubles the one after. */
    synchronized long nextNanos() {
        long d = next;
        next = Math.min(maxNanos, next * 2);
        return d;
    }

    synchronized void reset() {
        next = minNanos;
    }
}
