package org.smas.match.league;

import java.nio.file.Path;
import org.smas.match.MatchEngineKind;
import org.smas.match.launch.MatchConfig;
import org.smas.protocol.Side;
import org.smas.sim.play.MatchSetup;
import org.smas.sim.play.TeamKind;
import org.smas.transport.fault.FaultSpec;

/**
 * How a fixture becomes a match the engines can play today, in one place: a {@link MatchConfig} when each side
 * is coached (either side or both), baseline or dmod; a {@link MatchSetup} for
 * {@link TeamBotsFixture} when a side is a TeamBots team and the other baseline, dmod or a TeamBots team (in this
 * JVM only). Everything else is refused by
 * {@link #refusal} until the match configuration takes any team on either side; this class is what changes
 * then.
 */
final class FixtureSetup {
    private FixtureSetup() {
    }

    /** Why the engine cannot play the fixture yet, or null when it can. */
    static String refusal(Fixture f, MatchEngineKind engine) {
        LeagueTeam w = f.west();
        LeagueTeam e = f.east();
        String pair = f.pair() + ": ";
        if (w.teamBots() || e.teamBots()) {
            LeagueTeam other = w.teamBots() ? e : w;
            if (other.kind().equals("coached")) {
                return pair + "a TeamBots team cannot meet the coached team yet";
            }
            if (other.hasOwnOptions()) {
                return pair + "a TeamBots team's opponent takes no options of its own yet";
            }
            return engine == MatchEngineKind.INPROC ? null
                    : pair + "TeamBots teams play on --engine inproc only yet";
        }
        return null; // two coached teams meet too: two coaches, ten RCSs
    }

    /** The match configuration of a fixture without a TeamBots team (see {@link #refusal}). */
    static MatchConfig config(Fixture f, Path logDir) {
        return MatchConfig.lockstep(f.seed(), f.minutes(), logDir).with(b -> {
            // each side's spec also sets the match's rule files and faults: the coached side's go last and win
            MatchConfig.Builder t = f.east().kind().equals("coached")
                    ? f.east().spec().apply(f.west().spec().apply(b, Side.WEST), Side.EAST)
                    : f.west().spec().apply(f.east().spec().apply(b, Side.EAST), Side.WEST);
            // each match draws its faults from its own seed, as a tournament's do
            return t.faultsSeed(FaultSpec.streamSeed(t.faultsSeed(), "match-" + f.seed()));
        });
    }

    /** The setup of a fixture with a TeamBots team: its TeamBots sides {@code remote}, as TeamBotsRoster wants. */
    static MatchSetup teamBotsSetup(Fixture f) {
        return new MatchSetup(f.seed(), f.minutes(), MatchSetup.DEFAULT_TICK_MS, kind(f.west()), kind(f.east()), true);
    }

    /** The rule files of a TeamBots fixture's built-in side ({@code --fcl-dir}); null for the bundled ones. */
    static Path fclDir(Fixture f) {
        LeagueTeam builtIn = f.west().teamBots() ? f.east() : f.west();
        return builtIn.teamBots() ? null : builtIn.spec().fclDir();
    }

    private static TeamKind kind(LeagueTeam t) {
        return t.teamBots() ? TeamKind.REMOTE : TeamKind.parse(t.kind());
    }
}
