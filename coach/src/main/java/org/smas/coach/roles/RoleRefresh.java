package org.smas.coach.roles;

import org.smas.protocol.ObjectIds;
import org.smas.protocol.Side;

/**
 * Periodic role refresh (DESIGN.md §4 step 5): on frame 2 and then every 9 frames (2, 11, 20, … counting the
 * coach's frames from 0), each player that got no instruction during the last 9 frames is re-sent its
 * current instruction, so a player that missed a message — or joined late — recovers.
 */
public final class RoleRefresh {

    static final int DEFAULT_PERIOD = 9;
    static final int DEFAULT_FIRST = 2;

    private final int firstId;
    private final int period;
    private final int first;
    private final long[] lastInstructed = new long[ObjectIds.TEAM_SIZE];

    public RoleRefresh(Side side) {
        this(side, DEFAULT_PERIOD, DEFAULT_FIRST);
    }

    private RoleRefresh(Side side, int period, int first) {
        if (period < 1 || first < 0) {
            throw new IllegalArgumentException("refresh period must be ≥ 1 and first frame ≥ 0");
        }
        this.firstId = ObjectIds.firstId(side);
        this.period = period;
        this.first = first;
        reset();
    }

    /** Forgets every player's history (a new game). */
    public void reset() {
        java.util.Arrays.fill(lastInstructed, Long.MIN_VALUE / 2);
    }

    /** Whether frame {@code n} (0-based) is a refresh frame. */
    public boolean isRefreshFrame(long n) {
        return n >= first && (n - first) % period == 0;
    }

    /** Records that {@code robotId} was instructed on frame {@code n}. */
    public void noteInstructed(int robotId, long n) {
        lastInstructed[slot(robotId)] = n;
    }

    /** True when {@code robotId} got no instruction in the {@code period} frames up to and including {@code n}. */
    public boolean isStale(int robotId, long n) {
        return lastInstructed[slot(robotId)] <= n - period;
    }

    private int slot(int robotId) {
        int s = robotId - firstId;
        if (s < 0 || s >= ObjectIds.TEAM_SIZE) {
            throw new IllegalArgumentException("robot " + robotId + " is not on this team");
        }
        return s;
    }
}
