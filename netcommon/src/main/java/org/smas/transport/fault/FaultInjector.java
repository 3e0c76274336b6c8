package org.smas.transport.fault;

import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.atomic.LongAdder;

/**
 * Applies a {@link FaultSpec} to a stream of messages: each offered delivery is lost, delivered once or
 * twice, now or later, in order or held back — decided by {@link FaultFates}, so the same seed and the
 * same messages get the same fates. Delays run on the given executor (the transport's event loop).
 * Thread-safe.
 */
public final class FaultInjector {
    private final FaultFates fates;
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
        this.fates = new FaultFates(spec, seed);
        this.line = new DelayLine(executor, failed::increment);
        this.delayNanos = spec.delay().toNanos();
        this.jitterNanos = spec.jitter().toNanos();
    }

    public FaultSpec spec() {
        return fates.spec();
    }

    /**
     * Offers one message's delivery ({@code deliver} sends or hands it on; it runs twice for a duplicate); the
     * spec decides its fate. Returns false when the message is lost ({@code deliver} never runs).
     */
    public boolean submit(Runnable deliver) {
        offered.increment();
        FaultFates.Fate fate;
        synchronized (fates) {
            fate = fates.next();
        }
        if (fate.lost()) {
            lost.increment();
            return false;
        }
        long d = fate.delayNanos();
        if (d > 0) {
            delayed.increment();
        }
        if (fate.heldBack()) {
            reordered.increment();
            line.outOfOrder(d + Math.max(1_000_000L, delayNanos + jitterNanos), deliver);
        } else {
            line.inOrder(d, deliver);
        }
        if (fate.duplicated()) {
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
