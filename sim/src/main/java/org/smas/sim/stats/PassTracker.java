package org.smas.sim.stats;

import org.smas.protocol.ObjectIds;
import org.smas.report.PassCounts;
import org.smas.report.PassRecord;

/**
 * Ground-truth pass accounting from the simulator's own view of touches and kicks. A pass starts when told
 * ({@link #passStarted}) and is under way once the passer kicks; it is completed when the intended receiver is
 * the next robot to touch the ball (counted apart when another teammate is) within the time limit, before any
 * opponent and before the ball leaves play. Match thread only.
 */
public final class PassTracker {
    /** How a pass ended. */
    public enum Outcome { COMPLETED, COMPLETED_BY_TEAMMATE, INTERCEPTED, OUT_OF_PLAY, EXPIRED }

    /**
     * One pass, as the simulator saw it.
     *
     * @param plannedTick tick of the coach's instruction that ordered it (from its instruction copies), or −1
     * @param kickTick  tick of the pass kick
     * @param endTick   tick the pass ended
     * @param length    distance from the ball to the receiver at the kick (field units), or NaN if unknown
     * @param touchedBy the robot whose touch ended it (0 when none: out of play or expired)
     */
    public record Pass(long plannedTick, long kickTick, long endTick, int passer, int receiver, double length,
                       Outcome outcome, int touchedBy) {
        public PassRecord toRecord() {
            return new PassRecord(plannedTick < 0 ? null : plannedTick, kickTick, endTick, passer, receiver,
                    Double.isNaN(length) ? null : Math.round(length * 1000) / 1000.0,
                    outcome.name().toLowerCase(java.util.Locale.ROOT), touchedBy);
        }
    }

    private final long limitTicks;
    private final java.util.List<Pass> passes = new java.util.ArrayList<>();
    private double length = Double.NaN;

    private int passer;
    private int receiver;
    private long armedTick = -1;
    private long plannedTick = -1;
    private long kickTick = -1;

    private long started;
    private long completed;
    private long completedByTeammate;
    private long intercepted;
    private long outOfPlay;
    private long expired;

    /** @param limitTicks ticks a kicked pass may take to reach its receiver */
    public PassTracker(long limitTicks) {
        if (limitTicks < 1) {
            throw new IllegalArgumentException("pass time limit must be at least a tick");
        }
        this.limitTicks = limitTicks;
    }

    /** A pass kick whose length (ball to receiver) is known. */
    public void passStarted(int passer, int receiver, long tick, double length) {
        passStarted(passer, receiver, tick, length, -1);
    }

    /** A pass kick whose length is known, ordered by the coach at {@code plannedTick} (−1: unknown). */
    public void passStarted(int passer, int receiver, long tick, double length, long plannedTick) {
        passStarted(passer, receiver, tick);
        if (armedTick == tick) {
            this.length = length;
            this.plannedTick = plannedTick;
        }
    }

    /** A pass instruction: {@code passer} is to pass to {@code receiver} from {@code tick} on. */
    public void passStarted(int passer, int receiver, long tick) {
        if (!ObjectIds.isRobot(passer) || !ObjectIds.isRobot(receiver)) {
            throw new IllegalArgumentException("pass between robots, got " + passer + " to " + receiver);
        }
        if (armedTick >= 0) {
            if (passer == this.passer && receiver == this.receiver) {
                return; // the passer kicking its own pass again: still the same pass
            }
            expired++; // a new pass while one is open: the open one did not arrive
            end(tick, Outcome.EXPIRED, 0);
        }
        this.passer = passer;
        this.receiver = receiver;
        this.armedTick = tick;
        this.kickTick = -1;
        this.length = Double.NaN;
        this.plannedTick = -1;
        started++;
    }

    /**
     * What happened to the ball in a tick's step: the robot that touched it last (0 = none), the robot that
     * kicked it (0 = none), and whether it left play (goal or reset).
     */
    public void onStep(long tick, int touchedBy, int kickedBy, boolean leftPlay) {
        if (armedTick < 0) {
            return;
        }
        if (kickTick < 0) {
            if (kickedBy == passer) {
                kickTick = tick;
            } else if (tick - armedTick > limitTicks) {
                expired++;
                end(tick, Outcome.EXPIRED, 0);
            }
            return;
        }
        if (touchedBy != 0 && touchedBy != passer) {
            Outcome o;
            if (touchedBy == receiver) {
                completed++;
                o = Outcome.COMPLETED;
            } else if (ObjectIds.sideOf(touchedBy) == ObjectIds.sideOf(passer)) {
                completedByTeammate++;
                o = Outcome.COMPLETED_BY_TEAMMATE;
            } else {
                intercepted++;
                o = Outcome.INTERCEPTED;
            }
            end(tick, o, touchedBy);
        } else if (leftPlay) {
            outOfPlay++;
            end(tick, Outcome.OUT_OF_PLAY, 0);
        } else if (tick - kickTick > limitTicks) {
            expired++;
            end(tick, Outcome.EXPIRED, 0);
        }
    }

    private void end(long tick, Outcome outcome, int touchedBy) {
        passes.add(new Pass(plannedTick, kickTick >= 0 ? kickTick : armedTick, tick, passer, receiver, length, outcome, touchedBy));
        armedTick = -1;
    }

    /** Every pass that has ended, in order. */
    public java.util.List<Pass> passes() {
        return java.util.List.copyOf(passes);
    }

    /** Whether a pass is under way (started and not ended). */
    public boolean open() {
        return armedTick >= 0;
    }

    public long completed() {
        return completed;
    }

    public PassCounts counts() {
        return new PassCounts(started, completed, completedByTeammate, intercepted, outOfPlay, expired);
    }

    /** Every pass that has ended, as reported. */
    public java.util.List<PassRecord> records() {
        return passes.stream().map(Pass::toRecord).toList();
    }
}
