package org.smas.teambots.host;

import java.util.EnumMap;
import java.util.Map;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.Side;
import org.smas.sim.match.Pilot;
import org.smas.sim.match.RelayedPilot;
import org.smas.sim.match.Roster;

/**
 * The pilots of a match with TeamBots teams on one or both sides; the other robots come from a base roster
 * (the simulator's built-in teams). The match setup names a TeamBots side {@code remote}: like a remote side,
 * it is commanded from outside the simulator's own teams, and its commands are in the match record, so a
 * replay needs neither the team nor its team path.
 */
public final class TeamBotsRoster implements Roster {
    private final Roster base;
    private final Map<Side, TeamBotsSide> sides = new EnumMap<>(Side.class);

    public TeamBotsRoster(Roster base, TeamBotsSide... teams) {
        this.base = base;
        for (TeamBotsSide t : teams) {
            if (sides.put(t.side(), t) != null) {
                throw new IllegalArgumentException("two TeamBots teams on " + t.side());
            }
        }
    }

    @Override
    public Pilot apply(int robotId) {
        TeamBotsSide team = sides.get(ObjectIds.sideOf(robotId));
        return team != null ? team.pilot(robotId) : base.apply(robotId);
    }

    @Override
    public RelayedPilot relayed(int robotId) {
        return ObjectIds.isRobot(robotId) && sides.containsKey(ObjectIds.sideOf(robotId)) ? null
                : base.relayed(robotId);
    }

    /** The TeamBots team of a side, or {@code null}. */
    public TeamBotsSide team(Side side) {
        return sides.get(side);
    }
}
