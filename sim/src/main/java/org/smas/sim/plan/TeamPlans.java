package org.smas.sim.plan;

import org.smas.protocol.CoachInstruction;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.PlayerInstruction;
import org.smas.protocol.Side;
import org.smas.protocol.SupportSpot;

/**
 * The plans of a match's coaches, one {@link PlanTracker} per side, so that two coached teams' orders never end
 * each other's. The live engine knows each copy's side from the intake it came through; a log tells it by the
 * robot ids the instruction names ({@link #sideOf}). One owner thread.
 */
public final class TeamPlans {
    private final PlanTracker west = new PlanTracker();
    private final PlanTracker east = new PlanTracker();
    private CoachPlan joined = CoachPlan.NONE;
    /** The side of the last instruction that named a robot: one that names none belongs with it. */
    private Side lastNamed = Side.WEST;

    /** Takes in {@code side}'s coach's instruction at {@code tick}; returns the plan of both now in force. */
    public CoachPlan apply(Side side, CoachInstruction c, long tick) {
        CoachPlan w = west.plan();
        CoachPlan e = east.plan();
        tracker(side).apply(c, tick);
        if (west.plan() != w || east.plan() != e) {
            joined = CoachPlan.join(west.plan(), east.plan());
        }
        return joined;
    }

    /** Takes in a recorded instruction, its side told by the robots it names. */
    public CoachPlan apply(CoachInstruction c, long tick) {
        Side named = sideOf(c);
        if (named != null) {
            lastNamed = named;
        }
        return apply(lastNamed, c, tick);
    }

    /** The side whose robots the instruction names, or {@code null} when it names none. */
    public static Side sideOf(CoachInstruction c) {
        for (PlayerInstruction p : c.players()) {
            if (ObjectIds.isRobot(p.robotId())) {
                return ObjectIds.sideOf(p.robotId());
            }
        }
        for (SupportSpot s : c.spots()) {
            if (ObjectIds.isRobot(s.robotId())) {
                return ObjectIds.sideOf(s.robotId());
            }
        }
        if (c.team() != null && ObjectIds.isRobot(c.team().object())) {
            return ObjectIds.sideOf(c.team().object());
        }
        return null;
    }

    /** Both plans in one. */
    public CoachPlan plan() {
        return joined;
    }

    /** As {@link PlanTracker#plannedTick}, for a pass of either team. */
    public long plannedTick(int passer, int receiver) {
        long t = west.plannedTick(passer, receiver);
        return t >= 0 ? t : east.plannedTick(passer, receiver);
    }

    private PlanTracker tracker(Side side) {
        return side == Side.EAST ? east : west;
    }
}
