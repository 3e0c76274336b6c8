package org.smas.match.league;

import java.nio.file.Path;
import java.util.Map;
import java.util.TreeMap;
import java.util.function.UnaryOperator;
import org.smas.match.MatchEngineKind;
import org.smas.match.MatchRunner;
import org.smas.match.launch.MatchConfig;
import java.util.EnumMap;
import org.smas.protocol.Side;
import org.smas.teambots.host.TeamBotsTeam;
import org.smas.teambots.load.TeamPath;
import org.smas.teambots.load.TeamRefused;

/**
 * The league's matches on the real engines: built-in and coached teams through the engine's {@link MatchRunner},
 * TeamBots teams through {@link TeamBotsFixture} in this JVM. TeamBots teams are loaded (and their linkage
 * checked) once, when this is made; each match gives every TeamBots side a fresh class loader.
 */
final class EngineMatches implements LeagueMatches {
    private final MatchEngineKind engine;
    private final MatchRunner runner;
    private final UnaryOperator<MatchConfig> tuning;
    private final Map<String, TeamBotsTeam> teamBots = new TreeMap<>();

    /**
     * @param teamPath where the TeamBots teams are (the caller closes it); null when the league has none
     * @param tuning   run-time settings that never change a result (time-out, JVM options)
     */
    EngineMatches(MatchEngineKind engine, MatchRunner runner, Iterable<LeagueTeam> teams, TeamPath teamPath,
                  UnaryOperator<MatchConfig> tuning) throws TeamRefused {
        this.engine = engine;
        this.runner = runner;
        this.tuning = tuning;
        for (LeagueTeam t : teams) {
            if (t.teamBots()) {
                if (teamPath == null) {
                    throw new IllegalArgumentException(t.label() + " needs --team-path");
                }
                teamBots.put(t.teamBotsClass(), TeamBotsTeam.load(teamPath, t.teamBotsClass()));
            }
        }
    }

    @Override
    public void check(Fixture f) {
        String refusal = FixtureSetup.refusal(f, engine);
        if (refusal != null) {
            throw new IllegalArgumentException(refusal);
        }
        if (!f.west().teamBots() && !f.east().teamBots()) {
            engine.check(FixtureSetup.config(f, Path.of("target", "league-check")));
        }
    }

    @Override
    public MatchOutcome play(Fixture f, Path logDir) throws Exception {
        if (f.west().teamBots() || f.east().teamBots()) {
            Map<Side, TeamBotsTeam> sides = new EnumMap<>(Side.class);
            if (f.west().teamBots()) {
                sides.put(Side.WEST, teamBots.get(f.west().teamBotsClass()));
            }
            if (f.east().teamBots()) {
                sides.put(Side.EAST, teamBots.get(f.east().teamBotsClass()));
            }
            return TeamBotsFixture.play(f, sides, logDir);
        }
        MatchConfig config = tuning.apply(FixtureSetup.config(f, logDir));
        return SummaryOutcome.of(runner.play(config).summary(), config.coachedSide());
    }
}
