package org.smas.sim.team;

import java.nio.file.Path;
import java.util.EnumMap;
import java.util.Map;
import java.util.function.Consumer;
import java.util.function.Supplier;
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
 * P}), hosted in the simulator on the match thread: the simulator process's and the in-process engine's one way
 * of hosting them. The match setup names such a side {@code remote}: its commands go into the record, so
 * {@code smas replay} verifies the match without the team. The engine waits for no hosted robot (none has a
 * {@link RelayedPilot}). The teams' console lines (their {@code System.out} and {@code System.err}, prefixed with
 * the side) go to the console file ({@code smas sim --team-console FILE}; a match's is {@link #CONSOLE_LOG} in its
 * log folder), else to the simulator's log.
 */
public final class HostedTeams {
    /** The file a match's hosted teams' console lines go to, in the match's log folder (either engine). */
    public static final String CONSOLE_LOG = "teambots-console.log";

    private final Map<Side, TeamHost.Spec> specs;
    private final String teamPath;
    private final Supplier<TeamConsole> consoles;
    private final Map<Side, HostedRobots> playing = new EnumMap<>(Side.class);
    private TeamConsole console;
    private boolean finished;

    private HostedTeams(String west, String east, String teamPath, Supplier<TeamConsole> consoles) {
        this.specs = new EnumMap<>(Side.class);
        put(specs, Side.WEST, west);
        put(specs, Side.EAST, east);
        this.teamPath = teamPath;
        this.consoles = consoles;
    }

    /**
     * The hosted teams among the two sides as written ({@code teambots:CLASS}; every other team is the
     * simulator's own or remote), their console lines to {@code consoleFile}, or to the simulator's log when null.
     */
    public static HostedTeams of(String west, String east, String teamPath, Path consoleFile) {
        return new HostedTeams(west, east, teamPath, () -> TeamConsole.open(consoleFile));
    }

    /** Likewise, the console lines to {@code console}. */
    public static HostedTeams of(String west, String east, String teamPath, Consumer<String> console) {
        return new HostedTeams(west, east, teamPath, () -> TeamConsole.to(console));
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

    /**
     * The roster of a match: the hosted sides' robots played by their teams, every other one by {@code base}.
     *
     * @throws IllegalArgumentException when a team cannot be loaded
     * @throws java.io.UncheckedIOException when the console file cannot be written
     */
    public Roster over(MatchSetup setup, Roster base) {
        if (specs.isEmpty()) {
            return base;
        }
        console = consoles.get();
        try {
            for (Map.Entry<Side, TeamHost.Spec> e : specs.entrySet()) {
                int[] ids = new int[ObjectIds.TEAM_SIZE];
                for (int i = 0; i < ids.length; i++) {
                    ids[i] = ObjectIds.firstId(e.getKey()) + i;
                }
                TeamHost.Spec s = e.getValue();
                playing.put(e.getKey(), TeamHost.of(s).host(s.className(), teamPath, e.getKey(), ids, setup.seed(),
                        setup.tickMs(), console));
            }
        } catch (RuntimeException e) {
            finish(); // releases what the sides already hosted were loaded from
            throw e;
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

            @Override
            public String hostedTeam(Side side) {
                TeamHost.Spec s = specs.get(side);
                return s != null ? s.toString() : base.hostedTeam(side);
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

    /**
     * The final whistle: every hosted team's end-of-trial calls; the console file is then complete.
     *
     * @throws java.io.UncheckedIOException when the console file cannot be written
     */
    public void finish() {
        if (finished) {
            return;
        }
        finished = true;
        playing.values().forEach(HostedRobots::finish);
        if (console != null) {
            console.close();
        }
    }

    /** How many of {@code side}'s team's calls threw (0 for a side not hosted). */
    public long failures(Side side) {
        HostedRobots team = playing.get(side);
        return team == null ? 0 : team.failures();
    }
}
