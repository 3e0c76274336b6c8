package org.smas.sim;

import java.util.concurrent.locks.LockSupport;
import java.util.concurrent.locks.ReentrantLock;
import java.util.function.BooleanSupplier;

/**
 * Lockstep played by the answers: while the game runs, the thread that delivers the last answer to a frame (the
 * action port's event loop) plays the next tick itself, at once, instead of waking the match thread for it. The match
 * thread only waits for the game state to change, and plays a tick itself when an answer is missing for the lockstep
 * time-out. Ticks hold one lock, so one thread at a time plays, in the same order as the match thread alone would:
 * the record does not depend on which thread played a tick.
 */
final class AnswerDrivenTicks {
    /** Plays one tick (under the lock) and says whether the game runs on. */
    @FunctionalInterface
    interface Tick {
        boolean play();
    }

    private final ReentrantLock lock = new ReentrantLock();
    private final BooleanSupplier allAnswered;
    private final BooleanSupplier running;
    private final long timeoutNanos;
    private final MatchCounters counters;
    /** Whether answers play ticks now, and the tick to play (written under the lock). */
    private volatile Tick tick;
    private volatile long lastTickNanos;
    private volatile RuntimeException failure;
    private volatile Thread waiter;

    AnswerDrivenTicks(BooleanSupplier allAnswered, BooleanSupplier running, long timeoutNanos,
                      MatchCounters counters) {
        this.allAnswered = allAnswered;
        this.running = running;
        this.timeoutNanos = timeoutNanos;
        this.counters = counters;
    }

    /**
     * The last answer to the frame may have come in (answer thread). Returns whether answers play the ticks now, in
     * which case it played the tick if it was the last; otherwise the caller wakes the match thread as before.
     */
    boolean answered() {
        lock.lock();
        try {
            if (tick == null) {
                return false;
            }
            if (running.getAsBoolean() && allAnswered.getAsBoolean()) {
                play(tick);
            }
            return true;
        } finally {
            lock.unlock();
        }
    }

    /**
     * Match thread: sends the running game's first frame with {@code announce}, then lets the answers play {@code t}
     * until the game stops running (a command, the end), playing it itself after each lockstep time-out. A failure of
     * a tick on another thread is thrown here.
     */
    void run(Runnable announce, Tick t) {
        waiter = Thread.currentThread();
        lock.lock();
        try {
            announce.run();
            lastTickNanos = System.nanoTime();
            tick = t;
            if (allAnswered.getAsBoolean()) {
                play(t); // every answer came before the answers could play it
            }
        } finally {
            lock.unlock();
        }
        try {
            while (tick != null && running.getAsBoolean()) {
                long left = lastTickNanos + timeoutNanos - System.nanoTime();
                if (left > 0) {
                    LockSupport.parkNanos(this, left);
                    continue;
                }
                lock.lock();
                try {
                    if (running.getAsBoolean() && System.nanoTime() - lastTickNanos >= timeoutNanos) {
                        counters.lockstepTimedOut();
                        play(t);
                    }
                } finally {
                    lock.unlock();
                }
            }
        } finally {
            lock.lock();
            tick = null;
            lock.unlock();
        }
        RuntimeException e = failure;
        if (e != null) {
            failure = null;
            throw e;
        }
    }

    private void play(Tick t) {
        boolean on;
        try {
            on = t.play();
        } catch (RuntimeException e) {
            failure = e;
            on = false;
        }
        lastTickNanos = System.nanoTime();
        if (!on) {
            tick = null;
            Thread w = waiter;
            if (w != null && w != Thread.currentThread()) {
                LockSupport.unpark(w);
            }
        }
    }
}
