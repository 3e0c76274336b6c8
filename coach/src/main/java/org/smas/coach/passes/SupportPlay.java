package org.smas.coach.passes;

import java.util.function.IntPredicate;
import org.smas.coach.roles.RoleBook;
import org.smas.coach.world.WorldModel;
import org.smas.protocol.ObjectIds;

/**
 * Who supports where, frame by frame: re-plans the {@link SupportPlanner}'s spots every few frames while we
 * control the ball, and says which players must hear of it — a new or moved spot, a spot to renew before it runs
 * out on the robot, a supporter dropped — so the coach speaks only when support changes. Support stops a few
 * frames after we lose the ball. Spots are team-relative. Decision thread only.
 */
public final class SupportPlay {
    /** Spots are re-planned every this many frames (the robots run 0.3 units/s: 1 cm a frame). */
    static final int PLAN_EVERY = 4;
    /** A spot that moved this far is sent again. */
    static final double MOVED = 0.08;
    /** A spot is renewed this often (the robot forgets it after 80 frames). */
    static final int RENEW_FRAMES = 40;
    /** Frames without the ball before support play stops. */
    static final int LOST_FRAMES = 8;

    private final SupportPlanner planner;
    private final boolean[] active = new boolean[ObjectIds.TEAM_SIZE];
    private final double[] x = new double[ObjectIds.TEAM_SIZE];
    private final double[] y = new double[ObjectIds.TEAM_SIZE];
    private final long[] sentAt = new long[ObjectIds.TEAM_SIZE];
    private int carrierSlot = -1;
    private int lostFor;
    /** Scratch: the slots this plan keeps. */
    private final boolean[] keep = new boolean[ObjectIds.TEAM_SIZE];

    /** @param supporters how many teammates support the carrier at most, 0..3 (0 = no support play) */
    public SupportPlay(int supporters) {
        this.planner = new SupportPlanner(supporters);
    }

    /** What changed on a frame. */
    public enum Change { NONE, SPOTS, STARTED, STOPPED }

    /**
     * Updates support on frame {@code n}; marks in {@code instruct} the slots whose instruction changed.
     * Returns {@link Change#STARTED} when support began or the carrier changed (the team strategy changes),
     * {@link Change#STOPPED} when it ended (everyone's spots are void), else whether spots changed.
     */
    public Change update(WorldModel world, RoleBook roles, IntPredicate permitted, long n, boolean[] instruct) {
        if (planner.wanted() == 0) {
            return Change.NONE;
        }
        boolean any = anyActive();
        if (!world.weControlBall()) {
            if (any && ++lostFor >= LOST_FRAMES) {
                for (int s = 0; s < ObjectIds.TEAM_SIZE; s++) {
                    instruct[s] |= active[s];
                }
                reset();
                return Change.STOPPED;
            }
            return Change.NONE;
        }
        lostFor = 0;
        if (n % PLAN_EVERY != 0) {
            return Change.NONE;
        }
        SupportPlanner.Spot[] spots = planner.plan(world, roles, permitted);
        if (spots.length == 0 && !any) {
            return Change.NONE;
        }
        boolean changed = false;
        java.util.Arrays.fill(keep, false);
        for (SupportPlanner.Spot spot : spots) {
            int s = spot.slot();
            keep[s] = true;
            boolean moved = !active[s] || Math.hypot(spot.x() - x[s], spot.y() - y[s]) > MOVED;
            if (moved || n - sentAt[s] >= RENEW_FRAMES) {
                active[s] = true;
                x[s] = spot.x();
                y[s] = spot.y();
                sentAt[s] = n;
                instruct[s] = true;
                changed = true;
            }
        }
        for (int s = 0; s < ObjectIds.TEAM_SIZE; s++) {
            if (active[s] && !keep[s]) {
                active[s] = false; // dropped: its role, sent without a spot, ends support for it
                instruct[s] = true;
                changed = true;
            }
        }
        int carrier = anyActive() ? world.ourNearestToBall() : -1;
        if (carrier != carrierSlot) {
            carrierSlot = carrier;
            return carrier < 0 ? Change.STOPPED : Change.STARTED;
        }
        return changed ? Change.SPOTS : Change.NONE;
    }

    /** Forgets every spot (the team strategy went back to none, which voids them on the robots). */
    public void reset() {
        java.util.Arrays.fill(active, false);
        carrierSlot = -1;
        lostFor = 0;
    }

    public boolean isActive() {
        return carrierSlot >= 0;
    }

    /** Our slot the supporters support (the carrier when support started or last changed), or −1. */
    public int carrierSlot() {
        return carrierSlot;
    }

    /** Whether slot {@code s} has a spot. */
    public boolean hasSpot(int s) {
        return active[s];
    }

    public double spotX(int s) {
        return x[s];
    }

    public double spotY(int s) {
        return y[s];
    }

    private boolean anyActive() {
        for (boolean a : active) {
            if (a) {
                return true;
            }
        }
        return false;
    }
}
