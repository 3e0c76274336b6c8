package org.smas.protocol;

import java.util.List;

/**
 * Coach → RCS: {@code CH 2;TAG t;[FR frameTag;][GS s o;]{ID id s o;}}.
 *
 * @param frameTag the vision frame this answers (extension piece {@code FR}; in lockstep the coach answers
 *                 every frame, possibly with no other piece), or −1
 * @param team     the team strategy, or {@code null}
 */
public record CoachInstruction(long tag, long frameTag, TeamStrategy team, List<PlayerInstruction> players)
        implements Message {

    public CoachInstruction {
        players = List.copyOf(players);
    }

    @Override
    public int channel() {
        return Channel.COACH;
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
