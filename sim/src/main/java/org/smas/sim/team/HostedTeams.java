package org.smas.sim.team;

import java.util.EnumMap;
import java.util.Map;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.Side;
import org.smas.protocol.VisionFrame;
import org.smas.rcs.behaviour.Command;
import org.smas.rcs.hosted.HostedRobots;
import org.smas.rcs.hosted.TeamHost;
import org.smas.sim.play.MatchSetup;
import org.smas.sim.play.Pilot;
import org.smas.sim.play.RelayedPilot;
import org.smas.sim.play.Roster;
import org.smas.sim.play.RobotCommand;

/**
 * The sides of {@code smas sim} played by teams written outside SMAS ({@code --west teambots:CLASS --team-path
 * P}), hosted in the simulator on the match thread, as the in-process engine hosts them. The match setup names
 * such a side {@code remote}: its commands go into the record, so {@code smas replay} verifies the match without
 * the team. The engine waits for no hosted robot (none has a {@link RelayedPilot}). The teams' console lines go
 * to the simulator's log.
 */
public final class HostedTeams {
    private static final Logger LOG = LoggerFactory.getLogger(HostedTeams.class);

    private final Map<Side, TeamHost.Spec> specs;
    private final String teamPath;
    private final Map<Side, HostedRobots> playing = new EnumMap<>(Side.class);

    private HostedTeams(Map<Side, TeamHost.Spec> specs, String teamPath) {
        this.specs = specs;
        this.teamPath = teamPath;
    }

    /**
     * The hosted teams among the two sides as written ({@code teambots:CLASS}; every other team is the
     * simulator's own or remote).
     */
    public static HostedTeams of(String west, String east, String teamPath) {
        Map<Side, TeamHost.Spec> specs = new EnumMap<>(Side.class);
        put(specs, Side.WEST, west);
        put(specs, Side.EAST, east);
        return new HostedTeams(specs, teamPath);
    }

    private static void put(Map<Side, TeamHost.Spec> specs, Side side, String written) {
        TeamHost.Spec s = TeamHost.Spec.parse(written);
        if (s != null) {
            specs.put(side, s);
        }
    }

    public boolean isEmpty() {
        return specs.isEmpty();
    }

    /**
     * Loads and checks every hosted team, before anything starts.
     *
     * @throws IllegalArgumentException naming the team and what it misses (or that no host is on the class path)
     */
    public void check() {
        specs.values().forEach(s -> TeamHost.of(s).check(s.className(), teamPath));
    }

    /** The roster of a match: the hosted sides' robots played by their teams, every other one by {@code base}. */
    public Roster over(MatchSetup setup, Roster base) {
        if (specs.isEmpty()) {
            return base;
        }
        for (Map.Entry<Side, TeamHost.Spec> e : specs.entrySet()) {
            int[] ids = new int[ObjectIds.TEAM_SIZE];
            for (int i = 0; i < ids.length; i++) {
                ids[i] = ObjectIds.firstId(e.getKey()) + i;
            }
            TeamHost.Spec s = e.getValue();
            playing.put(e.getKey(), TeamHost.of(s).host(s.className(), teamPath, e.getKey(), ids, setup.seed(),
                    setup.tickMs(), line -> LOG.info("team console {}", line)));
        }
        return new Roster() {
            @Override
            public Pilot apply(int robotId) {
                HostedRobots team = playing.get(ObjectIds.sideOf(robotId));
                return team == null ? base.apply(robotId) : hostedPilot(team, robotId);
            }

            @Override
            public RelayedPilot relayed(int robotId) {
                return ObjectIds.isRobot(robotId) && playing.containsKey(ObjectIds.sideOf(robotId)) ? null
                        : base.relayed(robotId);
            }
        };
    }

    /** A hosted robot's pilot: its team's command for each frame, and the label its team shows under it. */
    private static Pilot hostedPilot(HostedRobots team, int robotId) {
        return new Pilot() {
            @Override
            public RobotCommand decide(VisionFrame frame) {
                return command(team, robotId, frame);
            }

            @Override
            public String displayString() {
                return team.displayString(robotId);
            }
        };
    }

    private static RobotCommand command(HostedRobots team, int robotId, VisionFrame frame) {
        Command c = team.decide(robotId, frame);
        return c == null ? null : new RobotCommand(c.heading(), c.speed(), c.kick());
    }

    /** The final whistle: every hosted team's end-of-trial calls. */
    public void finish() {
        playing.values().forEach(HostedRobots::finish);
        playing.clear();
    }
}
