package org.smas.transport.fault;

import java.util.ArrayDeque;
import java.util.concurrent.RejectedExecutionException;
import java.util.concurrent.ScheduledExecutorService;
import java.util.concurrent.TimeUnit;

/**
 * Delivers delayed messages in the order they were offered: every delivery is scheduled on the executor (a
 * channel's event loop, no sleeping thread) at a due time that never goes back, and each firing delivers the
 * head of a FIFO, so even equal or crossing timer deadlines cannot swap two messages.
 */
final class DelayLine {
    private final ScheduledExecutorService executor;
    private final ArrayDeque<Runnable> fifo = new ArrayDeque<>();
    private final Runnable deliverHead = this::deliverHead;
    private final Runnable onFailure;
    private long lastDue = Long.MIN_VALUE;

    DelayLine(ScheduledExecutorService executor, Runnable onFailure) {
        this.executor = executor;
        this.onFailure = onFailure;
    }

    /** Delivers {@code r} after {@code delayNanos}, but never before anything offered earlier. */
    void inOrder(long delayNanos, Runnable r) {
        long now = System.nanoTime();
        boolean inline;
        long wait;
        synchronized (this) {
            long due = lastDue == Long.MIN_VALUE ? now + delayNanos : Math.max(now + delayNanos, lastDue);
            lastDue = due;
            inline = delayNanos == 0 && fifo.isEmpty() && due - now <= 0;
            if (!inline) {
                fifo.add(r);
            }
            wait = due - now;
        }
        if (inline) {
            run(r);
        } else if (!schedule(wait, deliverHead)) {
            synchronized (this) {
                fifo.pollLast();
            }
            onFailure.run();
        }
    }

    /** Delivers {@code r} after {@code delayNanos}, outside the order (later messages may overtake it). */
    void outOfOrder(long delayNanos, Runnable r) {
        if (!schedule(delayNanos, () -> run(r))) {
            onFailure.run();
        }
    }

    private boolean schedule(long delayNanos, Runnable r) {
        try {
            if (delayNanos <= 0) {
                executor.execute(r);
            } else {
                executor.schedule(r, delayNanos, TimeUnit.NANOSECONDS);
            }
            return true;
        } catch (RejectedExecutionException e) {
            return false;
        }
    }

    private void deliverHead() {
        Runnable r;
        synchronized (this) {
            r = fifo.poll();
        }
        if (r != null) {
            run(r);
        }
    }

    private void run(Runnable r) {
        try {
            r.run();
        } catch (RuntimeException e) {
            onFailure.run();
        }
    }
}
