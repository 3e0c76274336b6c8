package org.smas.sim.plan;

import java.util.Map;
import java.util.TreeMap;
import org.smas.protocol.CoachInstruction;
import org.smas.protocol.PlayerInstruction;
import org.smas.protocol.Strategy;
import org.smas.protocol.SupportSpot;
import org.smas.protocol.TeamStrategy;

/**
 * Follows the coach's instructions, in the order it sent them, to the {@link CoachPlan} in force:
 * <ul>
 *   <li>{@code ID p 3 r} orders a pass from p to r (planned at that instruction's tick; the same order repeated by a
 *       role refresh keeps its tick); it stands until p is told something else or the team strategy becomes
 *       none ({@code GS 0 0}, how the coach ends a pass);</li>
 *   <li>{@code SP r x y} puts r's support spot at (x, y); as on the robot (docs/PROTOCOL.md 4.4), an instruction
 *       for r without an {@code SP} for r ends r's spot, and spots stand while the team assists the same robot
 *       ({@code GS 5 c}): {@code GS 0 0} or an assist of another robot clears them.</li>
 * </ul>
 * An instruction that says nothing (a lockstep answer with only its frame tag) leaves the plan as it is.
 * One owner thread (the match thread, or the loader of a log).
 */
public final class PlanTracker {
    private CoachPlan.PlannedPass pass;
    /** The order ended last: a kick the coach has already seen off still belongs to it. */
    private CoachPlan.PlannedPass ended;
    private final Map<Integer, SupportSpot> spots = new TreeMap<>();
    private int assisted = -1;
    private CoachPlan plan = CoachPlan.NONE;

    /** Takes in an instruction recorded (or received) at {@code tick}; returns the plan now in force. */
    public CoachPlan apply(CoachInstruction c, long tick) {
        if (c.saysNothing()) {
            return plan; // nothing said: no new plan to build (every frame in lockstep)
        }
        TeamStrategy team = c.team();
        if (team != null) {
            int target = team.strategy() == Strategy.TEAM_ASSIST ? team.object() : -1;
            if (target != assisted) {
                spots.clear();
                assisted = target;
            }
            if (target < 0) {
                end();
            }
        }
        for (PlayerInstruction p : c.players()) {
            boolean passes = p.strategy() == Strategy.PASS;
            if (pass != null && pass.passer() == p.robotId() && !(passes && p.object() == pass.receiver())) {
                end();
            }
            if (passes && pass == null) {
                pass = new CoachPlan.PlannedPass(p.robotId(), p.object(), tick);
            }
            if (c.spotFor(p.robotId()) == null) {
                spots.remove(p.robotId());
            }
        }
        for (SupportSpot s : c.spots()) {
            spots.put(s.robotId(), s);
        }
        plan = new CoachPlan(pass, spots.values().stream().toList());
        return plan;
    }

    private void end() {
        if (pass != null) {
            ended = pass;
            pass = null;
        }
    }

    public CoachPlan plan() {
        return plan;
    }

    /**
     * The tick the pass {@code passer → receiver} was ordered: the order in force, else the one ended last; −1
     * when neither is that pass.
     */
    public long plannedTick(int passer, int receiver) {
        if (is(pass, passer, receiver)) {
            return pass.plannedTick();
        }
        return is(ended, passer, receiver) ? ended.plannedTick() : -1;
    }

    private static boolean is(CoachPlan.PlannedPass p, int passer, int receiver) {
        return p != null && p.passer() == passer && p.receiver() == receiver;
    }
}
