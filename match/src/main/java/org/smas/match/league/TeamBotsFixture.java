package org.smas.match.league;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.EnumMap;
import java.util.List;
import java.util.Map;
import org.smas.protocol.Side;
import org.smas.sim.play.Match;
import org.smas.sim.play.MatchSetup;
import org.smas.sim.team.TeamRoster;
import org.smas.teambots.host.TeamBotsRoster;
import org.smas.teambots.host.TeamBotsTeam;
import org.smas.teambots.load.TeamRefused;

/**
 * A headless lockstep match in this JVM with a TeamBots team on one side or both, the other side built in
 * (baseline or dmod), set up by {@link FixtureSetup#teamBotsSetup}: each TeamBots side gets a fresh class loader
 * and the match seed, as {@link TeamBotsRoster#of} sets them up. The teams' console lines go to
 * {@code console.txt} in the match's log folder.
 */
final class TeamBotsFixture {
    private TeamBotsFixture() {
    }

    /** @param teams each side's TeamBots team; the sides not in it play their built-in team */
    static MatchOutcome play(Fixture f, Map<Side, TeamBotsTeam> teams, Path logDir) throws TeamRefused, IOException {
        MatchSetup setup = FixtureSetup.teamBotsSetup(f);
        List<String> console = new ArrayList<>();
        TeamBotsRoster roster = TeamBotsRoster.of(setup, TeamRoster.of(setup, FixtureSetup.fclDir(f)),
                new EnumMap<>(teams), console::add);
        Match match = new Match(setup, roster);
        while (!match.finished()) {
            match.decide();
            match.advance();
        }
        for (Side s : teams.keySet()) {
            roster.team(s).finish();
        }
        Files.write(logDir.resolve("console.txt"), console);
        return new MatchOutcome(match.scoreWest(), match.scoreEast(), match.tick(), MatchOutcome.Passes.NONE,
                MatchOutcome.Passes.NONE);
    }
}
