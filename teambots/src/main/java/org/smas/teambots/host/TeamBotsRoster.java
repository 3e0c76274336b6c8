package org.smas.teambots.host;

import java.util.ArrayList;
import java.util.EnumMap;
import java.util.List;
import java.util.Map;
import java.util.function.Consumer;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.Side;
import org.smas.sim.play.MatchSetup;
import org.smas.sim.play.Pilot;
import org.smas.sim.play.RelayedPilot;
import org.smas.sim.play.Roster;
import org.smas.sim.play.TeamKind;
import org.smas.teambots.load.TeamRefused;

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

    /**
     * The roster of a match whose TeamBots sides are {@code teams} (each side marked {@code remote} in
     * {@code setup}), every other robot from {@code base}: each side gets a fresh class loader, the match's seed
     * and tick, and writes its console lines, prefixed with the side, to {@code console}. This is what a launcher
     * that accepts {@code teambots:CLASS} on a side builds.
     */
    public static TeamBotsRoster of(MatchSetup setup, Roster base, Map<Side, TeamBotsTeam> teams,
                                    Consumer<String> console) throws TeamRefused {
        List<TeamBotsSide> sides = new ArrayList<>();
        for (Map.Entry<Side, TeamBotsTeam> e : teams.entrySet()) {
            if (setup.team(e.getKey()) != TeamKind.REMOTE) {
                throw new IllegalArgumentException("the setup must name the TeamBots side " + e.getKey() + " remote");
            }
            sides.add(e.getValue().newSide(e.getKey(), setup.seed(), setup.tickMs(),
                    TeamBotsHost.sideConsole(e.getKey(), console)));
        }
        return new TeamBotsRoster(base, sides.toArray(TeamBotsSide[]::new));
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
