package org.smas.sim.stats;

import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import org.smas.protocol.ObjectIds;
import org.smas.report.PassCounts;
import org.smas.report.PassRecord;

/**
 * Ground-truth pass accounting from the simulator's own view of touches and kicks, by the honest count
 * (docs/PASSES.md). A pass starts with a pass kick ({@link #passStarted}); it is completed when the intended
 * receiver is the next robot to touch the ball (counted apart when another teammate is) within the time limit,
 * before any opponent and before the ball leaves play. One pass order makes at most one pass: a kick of an order
 * whose pass has already ended (a blocked pass kicked again) is not another. A pass counts only when the ball
 * travelled at least {@link PassCounts#MIN_TRAVEL} from the kick to where it ended; shorter ones are reported
 * apart. Match thread only.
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
     * @param travel    distance from the ball at the kick to the ball where the pass ended (for a ball that left
     *                  play, its last place in play)
     * @param touchedBy the robot whose touch ended it (0 when none: out of play or expired)
     */
    public record Pass(long plannedTick, long kickTick, long endTick, int passer, int receiver, double length,
                       double travel, Outcome outcome, int touchedBy) {

        /** Whether the ball travelled too little for a pass (a touch over, a block at once). */
        public boolean isShort() {
            return travel < PassCounts.MIN_TRAVEL;
        }

        public PassRecord toRecord() {
            return new PassRecord(plannedTick < 0 ? null : plannedTick, kickTick, endTick, passer, receiver,
                    Double.isNaN(length) ? null : round(length), round(travel), isShort(),
                    outcome.name().toLowerCase(Locale.ROOT), touchedBy);
        }

        private static double round(double v) {
            return Math.round(v * 1000) / 1000.0;
        }
    }

    private final long limitTicks;
    private final List<Pass> passes = new ArrayList<>();
    /** The orders (passer, planned tick) whose pass was kicked: a later kick of one of them is no new pass. */
    private final Set<Long> ordersKicked = new HashSet<>();
    /** The pass ended last, for kicks whose order is unknown. */
    private Pass last;

    private boolean open;
    private int passer;
    private int receiver;
    private long plannedTick = -1;
    private long kickTick = -1;
    private double length = Double.NaN;
    private boolean kickSeen;
    private double kickX;
    private double kickY;
    /** Where the ball was after the last step, the last place in play when a step sends it out. */
    private double ballX;
    private double ballY;

    /** @param limitTicks ticks a kicked pass may take to reach its receiver */
    public PassTracker(long limitTicks) {
        if (limitTicks < 1) {
            throw new IllegalArgumentException("pass time limit must be at least a tick");
        }
        this.limitTicks = limitTicks;
    }

    /** A pass kick whose order is unknown. */
    public void passStarted(int passer, int receiver, long tick) {
        passStarted(passer, receiver, tick, Double.NaN, -1);
    }

    /**
     * A pass kick at {@code tick} from {@code passer} to {@code receiver}, {@code length} from the ball, on the order
     * the coach gave at {@code plannedTick} (−1: unknown). The step's {@link #onStep} follows with the ball's place.
     */
    public void passStarted(int passer, int receiver, long tick, double length, long plannedTick) {
        if (!ObjectIds.isRobot(passer) || !ObjectIds.isRobot(receiver)) {
            throw new IllegalArgumentException("pass between robots, got " + passer + " to " + receiver);
        }
        if (open && passer == this.passer && receiver == this.receiver) {
            return; // the passer kicking its own pass again: still the same pass
        }
        if (alreadyKicked(passer, receiver, tick, plannedTick)) {
            return; // one order, one pass: its pass ended (blocked, say) and the passer kicked it again
        }
        if (open) {
            end(tick, Outcome.EXPIRED, 0); // a new pass while one is open: the open one did not arrive
        }
        if (plannedTick >= 0) {
            ordersKicked.add(orderKey(passer, plannedTick));
        }
        this.open = true;
        this.passer = passer;
        this.receiver = receiver;
        this.kickTick = tick;
        this.length = length;
        this.plannedTick = plannedTick;
        this.kickSeen = false;
    }

    /**
     * Whether this kick belongs to an order whose pass was already kicked: the same order (passer and planned
     * tick); for an unknown order, the same passer and receiver as the pass ended last, within the time limit of
     * its kick.
     */
    private boolean alreadyKicked(int passer, int receiver, long tick, long plannedTick) {
        if (plannedTick >= 0) {
            return ordersKicked.contains(orderKey(passer, plannedTick));
        }
        return last != null && last.plannedTick() < 0 && last.passer() == passer && last.receiver() == receiver
                && tick - last.kickTick() <= limitTicks;
    }

    private static long orderKey(int passer, long plannedTick) {
        return plannedTick * (ObjectIds.EAST_LAST + 1) + passer;
    }

    /**
     * What happened to the ball in a tick's step: the robot that touched it last (0 = none), the robot that
     * kicked it (0 = none), whether it left play (goal or reset), and where it is after the step.
     */
    public void onStep(long tick, int touchedBy, int kickedBy, boolean leftPlay, double x, double y) {
        double lastX = ballX;
        double lastY = ballY;
        ballX = x;
        ballY = y;
        if (!open) {
            return;
        }
        if (!kickSeen) {
            // the kick's own step: the ball leaves from here
            kickSeen = true;
            kickX = x;
            kickY = y;
            return;
        }
        if (touchedBy != 0 && touchedBy != passer) {
            Outcome o = touchedBy == receiver ? Outcome.COMPLETED
                    : ObjectIds.sideOf(touchedBy) == ObjectIds.sideOf(passer) ? Outcome.COMPLETED_BY_TEAMMATE
                    : Outcome.INTERCEPTED;
            end(tick, o, touchedBy);
        } else if (leftPlay) {
            ballX = lastX; // the last place in play (a goal or reset has put the ball elsewhere)
            ballY = lastY;
            end(tick, Outcome.OUT_OF_PLAY, 0);
            ballX = x;
            ballY = y;
        } else if (tick - kickTick > limitTicks) {
            end(tick, Outcome.EXPIRED, 0);
        }
    }

    private void end(long tick, Outcome outcome, int touchedBy) {
        double travel = kickSeen ? Math.hypot(ballX - kickX, ballY - kickY) : 0;
        last = new Pass(plannedTick, kickTick, tick, passer, receiver, length, travel, outcome, touchedBy);
        passes.add(last);
        open = false;
    }

    /** Every pass that has ended, in order (short ones included). */
    public List<Pass> passes() {
        return List.copyOf(passes);
    }

    /** Whether a pass is under way (kicked and not ended). */
    public boolean open() {
        return open;
    }

    /** Passes completed, by the honest count. */
    public long completed() {
        return counts().completed();
    }

    /** The counts by the honest count; a pass under way counts as open, not as kicked. */
    public PassCounts counts() {
        long[] n = new long[Outcome.values().length];
        long counted = 0;
        long tooShort = 0;
        for (Pass p : passes) {
            if (p.isShort()) {
                tooShort++;
            } else {
                counted++;
                n[p.outcome().ordinal()]++;
            }
        }
        return new PassCounts(counted, n[Outcome.COMPLETED.ordinal()], n[Outcome.COMPLETED_BY_TEAMMATE.ordinal()],
                n[Outcome.INTERCEPTED.ordinal()], n[Outcome.OUT_OF_PLAY.ordinal()], n[Outcome.EXPIRED.ordinal()],
                tooShort, open ? 1 : 0, open ? passer : 0);
    }

    /** Every pass that has ended, as reported. */
    public List<PassRecord> records() {
        return passes.stream().map(Pass::toRecord).toList();
    }
}
