package org.smas.match.inproc;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.EnumMap;
import java.util.List;
import java.util.Map;
import org.smas.match.launch.MatchConfig;
import org.smas.protocol.Side;
import org.smas.sim.play.MatchSetup;
import org.smas.sim.play.Roster;
import org.smas.teambots.host.TeamBotsHost;
import org.smas.teambots.host.TeamBotsRoster;
import org.smas.teambots.host.TeamBotsSide;
import org.smas.teambots.host.TeamBotsTeam;
import org.smas.teambots.load.TeamPath;
import org.smas.teambots.load.TeamRefused;

/**
 * The TeamBots teams of an in-process match ({@code teambots:CLASS} sides): each loaded from the match's team
 * path with its own class loader, seeded from the match seed, its console lines kept for
 * {@code teambots-console.log} in the match's log folder, and ended ({@code trialEnd}, {@code quit}) at the final
 * whistle.
 */
public final class TeamBotsSides {
    static final String CONSOLE_LOG = "teambots-console.log";

    private final TeamPath path;
    private final TeamBotsRoster roster;
    private final List<String> console;

    private TeamBotsSides(TeamPath path, TeamBotsRoster roster, List<String> console) {
        this.path = path;
        this.roster = roster;
        this.console = console;
    }

    /**
     * Loads every TeamBots side of {@code config} (linkage first), so a team that needs a class or member we do not
     * provide is refused before anything starts.
     *
     * @throws IllegalArgumentException naming the team and every missing name
     */
    public static void check(MatchConfig config) {
        TeamBotsHost host = new TeamBotsHost();
        for (Side s : config.teamBotsSides()) {
            host.check(config.side(s).teamBots(), config.game().teamPath());
        }
    }

    /** The roster with the TeamBots sides over {@code base}, or {@code null} when no TeamBots team plays. */
    static TeamBotsSides open(MatchConfig config, MatchSetup setup, Roster base) {
        if (config.teamBotsSides().isEmpty()) {
            return null;
        }
        // the loaders read the team's classes as they need them: the path stays open until the final whistle
        TeamPath path = TeamPath.parse(config.game().teamPath());
        List<String> console = Collections.synchronizedList(new ArrayList<>());
        try {
            return new TeamBotsSides(path, TeamBotsRoster.of(setup, base, load(config, path), console::add), console);
        } catch (TeamRefused | RuntimeException e) {
            closeQuietly(path);
            throw e instanceof TeamRefused r ? TeamBotsHost.refused(r) : (RuntimeException) e;
        }
    }

    private static Map<Side, TeamBotsTeam> load(MatchConfig config, TeamPath path) {
        Map<Side, TeamBotsTeam> teams = new EnumMap<>(Side.class);
        for (Side s : config.teamBotsSides()) {
            try {
                teams.put(s, TeamBotsTeam.load(path, config.side(s).teamBots()));
            } catch (TeamRefused e) {
                throw TeamBotsHost.refused(e);
            }
        }
        return teams;
    }

    Roster roster() {
        return roster;
    }

    /** The final whistle: every team's {@code trialEnd} and {@code quit}; their console lines to the log folder. */
    void finish(Path logDir) throws IOException {
        for (Side s : Side.values()) {
            TeamBotsSide t = roster.team(s);
            if (t != null) {
                t.finish();
            }
        }
        closeQuietly(path);
        synchronized (console) {
            Files.write(logDir.resolve(CONSOLE_LOG), console, StandardCharsets.UTF_8);
        }
    }

    private static void closeQuietly(TeamPath path) {
        try {
            path.close();
        } catch (IOException e) {
            // only jar handles: nothing of the match depends on them any more
        }
    }
}
