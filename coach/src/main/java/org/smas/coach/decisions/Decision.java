package org.smas.coach.decisions;

import java.util.List;
import org.smas.coach.passes.PassPlanner;
import org.smas.coach.roles.GoalieSwap;
import org.smas.protocol.PlayerInstruction;
import org.smas.protocol.SupportSpot;
import org.smas.protocol.TeamStrategy;

/**
 * What the coach decided on one frame: instructions for some players (at most one each, in id order) and
 * perhaps a team strategy, plus what caused them (for counting).
 *
 * @param players  player instructions, empty when none
 * @param spots    support spots of some of those players (field coordinates), empty when none
 * @param team     team strategy to announce, or {@code null}
 * @param swap     the goalie swap made this frame, or {@code null}
 * @param pass     the pass planned this frame, or {@code null}
 */
public record Decision(List<PlayerInstruction> players, List<SupportSpot> spots, TeamStrategy team,
                       GoalieSwap.Swap swap, PassPlanner.PassPlan pass) {

    /** Nothing to say. */
    public static final Decision NONE = new Decision(List.of(), List.of(), null, null, null);

    public Decision {
        players = List.copyOf(players);
        spots = List.copyOf(spots);
    }

    boolean isEmpty() {
        return players.isEmpty() && team == null;
    }

    /** The instruction for this robot, or {@code null}. */
    public PlayerInstruction forRobot(int robotId) {
        for (PlayerInstruction p : players) {
            if (p.robotId() == robotId) {
                return p;
            }
        }
        return null;
    }
}
