package org.smas.sim;

import java.util.concurrent.locks.LockSupport;
import java.util.function.BooleanSupplier;
import java.util.function.Supplier;
import org.smas.protocol.GameState;

/**
 * The match thread's clock (as MASON keeps its {@code Schedule} apart from the model): waits for the next tick,
 * the wall clock in real time, the remote robots' answers in lockstep. The engine wakes the thread when a
 * command arrives and, in lockstep, when the last answer to the frame arrives (once per tick). Match thread only.
 */
final class TickPacer {
    /** Realtime: after falling this many ticks behind, stop catching up and carry on from now. */
    private static final int MAX_CATCH_UP_TICKS = 4;

    private final ClockMode clock;
    private final long tickNanos;
    private final long lockstepTimeoutNanos;
    private final boolean anyRemote;
    private final Supplier<GameState> state;
    private final BooleanSupplier allAnswered;
    private final MatchCounters counters;

    /**
     * @param state       the engine's game state, which ends a wait when it changes
     * @param allAnswered whether every answer to the last frame is in (lockstep)
     */
    TickPacer(EngineSettings settings, boolean anyRemote, Supplier<GameState> state, BooleanSupplier allAnswered,
              MatchCounters counters) {
        this.clock = settings.clock();
        this.tickNanos = settings.setup().tickMs() * 1_000_000L;
        this.lockstepTimeoutNanos = settings.lockstepTimeoutMs() * 1_000_000L;
        this.anyRemote = anyRemote;
        this.state = state;
        this.allAnswered = allAnswered;
        this.counters = counters;
    }

    long tickNanos() {
        return tickNanos;
    }

    /** Waits for the next running tick after the one due at {@code deadline}; returns the new deadline. */
    long pace(long deadline) {
        if (clock == ClockMode.REALTIME) {
            long next = deadline + tickNanos;
            long now = System.nanoTime();
            if (now - next > MAX_CATCH_UP_TICKS * tickNanos) {
                counters.realtimeOverran();
                next = now;
            }
            return sleepUntil(next, GameState.RUNNING);
        }
        if (!anyRemote) {
            return deadline;
        }
        long limit = System.nanoTime() + lockstepTimeoutNanos;
        while (!allAnswered.getAsBoolean()) {
            long left = limit - System.nanoTime();
            if (left <= 0) {
                counters.lockstepTimedOut();
                break;
            }
            if (state.get() != GameState.RUNNING) {
                break;
            }
            LockSupport.parkNanos(this, left);
        }
        return System.nanoTime();
    }

    /** Parks until {@code deadline} or until the state leaves {@code while_}; returns the deadline. */
    long sleepUntil(long deadline, GameState while_) {
        long left;
        while ((left = deadline - System.nanoTime()) > 0 && state.get() == while_) {
            LockSupport.parkNanos(this, left);
        }
        return deadline;
    }
}
