package org.smas.match.league;

/**
 * One match of a league: a seed, who plays west, who plays east, and how long.
 */
record Fixture(long seed, LeagueTeam west, LeagueTeam east, double minutes) {

    /** The match's name in folders and files: {@code <west>_v_<east>-<seed>}. */
    public String name() {
        return west.slug() + "_v_" + east.slug() + "-" + seed;
    }

    /** The pair as a person reads it: {@code coached (west) v dmod (east)}. */
    public String pair() {
        return west.label() + " (west) v " + east.label() + " (east)";
    }
}
