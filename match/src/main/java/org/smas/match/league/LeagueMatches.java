package org.smas.match.league;

import java.nio.file.Path;

/**
 * Who plays a league's matches: the one seam between the league (schedule, table, ratings, files) and the
 * match engines. Thread-safe: a league plays several fixtures at a time.
 */
interface LeagueMatches {

    /** Refuses, with one line naming the pair, a fixture this cannot play; called before any match starts. */
    void check(Fixture fixture);

    /** Plays the fixture to its end; its logs, if any, go to {@code logDir}. */
    MatchOutcome play(Fixture fixture, Path logDir) throws Exception;
}
