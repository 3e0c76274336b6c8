package org.smas.match.league;

import java.nio.file.Path;
import java.util.function.UnaryOperator;
import org.smas.match.MatchEngineKind;
import org.smas.match.MatchRunner;
import org.smas.match.launch.MatchConfig;
import org.smas.teambots.host.TeamBotsTeam;
import org.smas.teambots.load.TeamPath;
import org.smas.teambots.load.TeamRefused;

/**
 * The league's matches on the real engines, every team through the engine's {@link MatchRunner}. TeamBots teams
 * are loaded (and their linkage checked) once, when this is made, so a team we cannot play is refused before any
 * match, and a fixture's check does not load them again; each match then loads its TeamBots sides afresh, each in
 * its own class loader.
 */
final class EngineMatches implements LeagueMatches {
    private final MatchEngineKind engine;
    private final MatchRunner runner;
    private final UnaryOperator<MatchConfig> tuning;
    /** The team path as the match configuration takes it; null when the league has no TeamBots team. */
    private final String teamPath;

    /**
     * @param teamPath where the TeamBots teams are (the caller closes it); null when the league has none
     * @param tuning   run-time settings that never change a result (time-out, JVM options)
     */
    EngineMatches(MatchEngineKind engine, MatchRunner runner, Iterable<LeagueTeam> teams, TeamPath teamPath,
                  UnaryOperator<MatchConfig> tuning) throws TeamRefused {
        this.engine = engine;
        this.runner = runner;
        this.tuning = tuning;
        this.teamPath = teamPath == null ? null : teamPath.spec();
        for (LeagueTeam t : teams) {
            if (t.teamBots()) {
                if (teamPath == null) {
                    throw new IllegalArgumentException(t.label() + " needs --team-path");
                }
                TeamBotsTeam.load(teamPath, t.teamBotsClass());
            }
        }
    }

    @Override
    public void check(Fixture f) {
        String refusal = FixtureSetup.refusal(f, engine, teamPath);
        if (refusal != null) {
            throw new IllegalArgumentException(refusal);
        }
    }

    @Override
    public MatchOutcome play(Fixture f, Path logDir) throws Exception {
        MatchConfig config = tuning.apply(FixtureSetup.config(f, logDir, teamPath));
        return SummaryOutcome.of(runner.play(config).summary(), config.coachedSides());
    }
}
