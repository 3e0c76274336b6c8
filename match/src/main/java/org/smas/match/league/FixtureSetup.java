package org.smas.match.league;

import java.nio.file.Path;
import org.smas.match.MatchEngineKind;
import org.smas.match.launch.MatchConfig;
import org.smas.match.launch.SideSetup;
import org.smas.protocol.Side;
import org.smas.transport.fault.FaultSpec;

/**
 * How a fixture becomes a match, in one place: the {@link MatchConfig} of its two teams, which every engine plays
 * (built-in, coached and TeamBots teams alike). What the match configuration or the engine cannot play is refused
 * by {@link #refusal}, naming the pair.
 */
final class FixtureSetup {
    private FixtureSetup() {
    }

    /**
     * Why the engine cannot play the fixture, or null when it can. Its TeamBots teams are not loaded here: the
     * league loads each team once, for all its fixtures.
     */
    static String refusal(Fixture f, MatchEngineKind engine, String teamPath) {
        try {
            engine.checkWithoutLoading(config(f, Path.of("target", "league-check"), teamPath));
            return null;
        } catch (IllegalArgumentException e) {
            return f.pair() + ": " + e.getMessage();
        }
    }

    /**
     * The match configuration of a fixture.
     *
     * @param teamPath where the TeamBots teams load from ({@code --team-path}); null when the league has none
     */
    static MatchConfig config(Fixture f, Path logDir, String teamPath) {
        return MatchConfig.lockstep(f.seed(), f.minutes(), logDir).with(b -> {
            // each side's spec also sets the match's rule files and faults: the coached side's go last and win
            MatchConfig.Builder t = f.east().kind().equals("coached")
                    ? apply(f.east(), apply(f.west(), b, Side.WEST), Side.EAST)
                    : apply(f.west(), apply(f.east(), b, Side.EAST), Side.WEST);
            // each match draws its faults from its own seed, as a tournament's do
            return t.teamPath(teamPath).faultsSeed(FaultSpec.streamSeed(t.faultsSeed(), "match-" + f.seed()));
        });
    }

    private static MatchConfig.Builder apply(LeagueTeam t, MatchConfig.Builder b, Side on) {
        if (!t.teamBots()) {
            return t.spec().apply(b, on);
        }
        SideSetup side = SideSetup.teamBots(t.teamBotsClass());
        return on == Side.WEST ? b.west(side) : b.east(side);
    }
}
