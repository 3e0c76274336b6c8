package org.smas.protocol;

import java.util.List;

/**
 * Coach → RCS: {@code CH 2;TAG t;[FR frameTag;][GS s o;]{ID id s o;}{SP id x y;}}.
 *
 * @param frameTag the vision frame this answers (extension piece {@code FR}; in lockstep the coach answers
 *                 every frame, possibly with no other piece), or −1
 * @param team     the team strategy, or {@code null}
 * @param spots    support spots (extension piece {@code SP}), at most one per robot
 */
public record CoachInstruction(long tag, long frameTag, TeamStrategy team, List<PlayerInstruction> players,
                               List<SupportSpot> spots)
        implements Message {

    public CoachInstruction {
        players = List.copyOf(players);
        spots = List.copyOf(spots);
    }

    /** An instruction without support spots. */
    public CoachInstruction(long tag, long frameTag, TeamStrategy team, List<PlayerInstruction> players) {
        this(tag, frameTag, team, players, List.of());
    }

    /** Whether it orders nothing: no team strategy, no player, no spot (a lockstep answer that only acknowledges). */
    public boolean saysNothing() {
        return team == null && players.isEmpty() && spots.isEmpty();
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

    /** The support spot for this robot, or {@code null}. */
    public SupportSpot spotFor(int robotId) {
        for (SupportSpot s : spots) {
            if (s.robotId() == robotId) {
                return s;
            }
        }
        return null;
    }
}
