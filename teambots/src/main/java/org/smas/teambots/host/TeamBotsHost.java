package org.smas.teambots.host;

import java.io.IOException;
import java.util.Locale;
import java.util.function.Consumer;
import org.smas.protocol.Side;
import org.smas.protocol.VisionFrame;
import org.smas.rcs.behaviour.Command;
import org.smas.rcs.hosted.HostedRobots;
import org.smas.rcs.hosted.TeamHost;
import org.smas.sim.play.DisplayString;
import org.smas.sim.play.Pilot;
import org.smas.sim.play.RobotCommand;
import org.smas.teambots.load.TeamPath;
import org.smas.teambots.load.TeamRefused;

/**
 * The host of TeamBots teams ({@code teambots:CLASS}), found with {@code ServiceLoader} by the simulator's
 * {@code HostedTeams} (a side hosted in the simulator: {@code smas sim --west teambots:CLASS}, either match engine,
 * {@code smas teambots check}) and by the RCS ({@code smas rcs --brain teambots:CLASS}): it loads and checks the
 * team ({@link TeamBotsTeam}) and plays its robots ({@link TeamBotsSide}).
 */
public final class TeamBotsHost implements TeamHost {

    @Override
    public String kind() {
        return "teambots";
    }

    @Override
    public void check(String className, String teamPath) {
        try (TeamPath path = open(className, teamPath)) {
            load(path, className);
        } catch (IOException e) {
            throw new IllegalArgumentException("--team-path " + teamPath + ": " + e.getMessage());
        }
    }

    @Override
    public HostedRobots host(String className, String teamPath, Side side, int[] robotIds, long seed, int tickMs,
                             Consumer<String> console) {
        // the side's loader reads the team's classes as they are needed: the path stays open until finish()
        TeamPath path = open(className, teamPath);
        try {
            TeamBotsSide team = load(path, className).newRobots(side, robotIds, seed, tickMs, sideConsole(side, console));
            return new Robots(team, path);
        } catch (TeamRefused e) {
            closeQuietly(path);
            throw refused(e);
        } catch (RuntimeException e) {
            closeQuietly(path);
            throw e;
        }
    }

    /** Console lines of {@code side}'s team, prefixed with the side. */
    private static Consumer<String> sideConsole(Side side, Consumer<String> console) {
        String prefix = side.name().toLowerCase(Locale.ROOT) + ": ";
        return line -> console.accept(prefix + line);
    }

    private static TeamPath open(String className, String teamPath) {
        if (teamPath == null) {
            throw new IllegalArgumentException("a TeamBots team (teambots:" + className + ") needs --team-path "
                    + "PATH[:PATH...]");
        }
        try {
            return TeamPath.parse(teamPath);
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException("--team-path " + teamPath + ": " + e.getMessage());
        }
    }

    private static TeamBotsTeam load(TeamPath path, String className) {
        try {
            return TeamBotsTeam.load(path, className);
        } catch (TeamRefused e) {
            throw refused(e);
        }
    }

    /** The refusal as every command reports it. */
    private static IllegalArgumentException refused(TeamRefused e) {
        return new IllegalArgumentException(e.getMessage() + " (refused before kick-off)");
    }

    private static void closeQuietly(TeamPath path) {
        try {
            path.close();
        } catch (IOException e) {
            // only jar handles: nothing of the match depends on them any more
        }
    }

    /** The hosted robots of one side, piloted by their TeamBots control systems. */
    private static final class Robots implements HostedRobots {
        private final TeamBotsSide team;
        private final TeamPath path;
        private final Pilot[] pilots = new Pilot[org.smas.protocol.ObjectIds.EAST_LAST + 1];
        /** Each robot's label as its team last gave it, and cleaned: read twice a tick, cleaned only when it changes. */
        private final String[] givenLabel = new String[pilots.length];
        private final String[] cleanLabel = new String[pilots.length];

        Robots(TeamBotsSide team, TeamPath path) {
            this.team = team;
            this.path = path;
        }

        @Override
        public Command decide(int robotId, VisionFrame frame) {
            Pilot p = pilots[robotId];
            if (p == null) {
                p = pilots[robotId] = team.pilot(robotId);
            }
            RobotCommand c = p.decide(frame);
            return c == null ? null : new Command(c.heading(), c.speed(), c.kick());
        }

        @Override
        public String displayString(int robotId) {
            Pilot p = pilots[robotId];
            if (p == null) {
                return null;
            }
            String given = p.displayString();
            if (given != givenLabel[robotId] || cleanLabel[robotId] == null) {
                givenLabel[robotId] = given;
                cleanLabel[robotId] = DisplayString.clean(given);
            }
            return cleanLabel[robotId];
        }

        @Override
        public long failures() {
            return team.failures();
        }

        @Override
        public void finish() {
            team.finish();
            closeQuietly(path);
        }
    }
}
