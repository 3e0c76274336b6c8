package org.smas.transport.fault;

import java.util.SplittableRandom;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.atomic.LongAdder;

/**
 * Applies a {@link FaultSpec} to a stream of messages: each offered delivery is lost, delivered once or
 * twice, now or later, in order or held back — decided by a seeded random sequence, so the same seed and the
 * same messages get the same fates. Delays run on the given executor (the transport's event loop).
 * Thread-safe.
 */
public final class FaultInjector {
    private final FaultSpec spec;
    private final SplittableRandom random;
    private final DelayLine line;
    private final long delayNanos;
    private final long jitterNanos;
    private final LongAdder offered = new LongAdder();
    private final LongAdder lost = new LongAdder();
    private final LongAdder duplicated = new LongAdder();
    private final LongAdder delayed = new LongAdder();
    private final LongAdder reordered = new LongAdder();
    private final LongAdder failed = new LongAdder();

    public FaultInjector(FaultSpec spec, long seed, ScheduledExecutorService executor) {
        this.spec = spec;
        this.random = new SplittableRandom(seed);
        this.line = new DelayLine(executor, failed::increment);
        this.delayNanos = spec.delay().toNanos();
        this.jitterNanos = spec.jitter().toNanos();
    }

    public FaultSpec spec() {
        return spec;
    }

    /**
     * Offers one message's delivery ({@code deliver} sends or hands it on; it runs twice for a duplicate); the
     * spec decides its fate. Returns false when the message is lost ({@code deliver} never runs).
     */
    public boolean submit(Runnable deliver) {
        offered.increment();
        boolean lose;
        boolean twice;
        boolean holdBack;
        long d;
        synchronized (random) {
            lose = spec.loss() > 0 && random.nextDouble() < spec.loss();
            twice = spec.dup() > 0 && random.nextDouble() < spec.dup();
            holdBack = spec.reorder() > 0 && random.nextDouble() < spec.reorder();
            d = delayNanos;
            if (jitterNanos > 0) {
                d += random.nextLong(-jitterNanos, jitterNanos + 1);
            }
        }
        if (lose) {
            lost.increment();
            return false;
        }
        d = Math.max(0, d);
        if (d > 0) {
            delayed.increment();
        }
        if (holdBack) {
            reordered.increment();
            line.outOfOrder(d + Math.max(1_000_000L, delayNanos + jitterNanos), deliver);
        } else {
            line.inOrder(d, deliver);
        }
        if (twice) {
            duplicated.increment();
            line.inOrder(d, deliver);
        }
        return true;
    }

    public FaultStats stats() {
        return new FaultStats(offered.sum(), lost.sum(), duplicated.sum(), delayed.sum(), reordered.sum(),
                failed.sum());
    }
}
