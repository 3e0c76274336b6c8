package org.smas.sim.stats;

import java.util.LinkedHashMap;
import java.util.Map;
import org.smas.protocol.ObjectIds;

/**
 * Ground-truth pass accounting from the simulator's own view of touches and kicks. A pass starts when told
 * ({@link #passStarted}) and is under way once the passer kicks; it is completed when the intended receiver is
 * the next robot to touch the ball (counted apart when another teammate is) within the time limit, before any
 * opponent and before the ball leaves play. Match thread only.
 */
public final class PassTracker {
    private final long limitTicks;

    private int passer;
    private int receiver;
    private long armedTick = -1;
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
        }
        this.passer = passer;
        this.receiver = receiver;
        this.armedTick = tick;
        this.kickTick = -1;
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
                armedTick = -1;
            }
            return;
        }
        if (touchedBy != 0 && touchedBy != passer) {
            if (touchedBy == receiver) {
                completed++;
            } else if (ObjectIds.sideOf(touchedBy) == ObjectIds.sideOf(passer)) {
                completedByTeammate++;
            } else {
                intercepted++;
            }
            armedTick = -1;
        } else if (leftPlay) {
            outOfPlay++;
            armedTick = -1;
        } else if (tick - kickTick > limitTicks) {
            expired++;
            armedTick = -1;
        }
    }

    public long completed() {
        return completed;
    }

    public Map<String, Object> summary() {
        Map<String, Object> m = new LinkedHashMap<>();
        m.put("started", started);
        m.put("completed", completed);
        m.put("completed_by_other_teammate", completedByTeammate);
        m.put("intercepted", intercepted);
        m.put("out_of_play", outOfPlay);
        m.put("expired", expired);
        return m;
    }
}
