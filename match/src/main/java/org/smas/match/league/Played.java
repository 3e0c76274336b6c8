package org.smas.match.league;

/** A fixture played to its end, and how it went. */
public record Played(Fixture fixture, MatchOutcome outcome) {

    /** Goals of {@code team} in this match (it played one side). */
    int goalsOf(LeagueTeam team) {
        return fixture.west().equals(team) ? outcome.goalsWest() : outcome.goalsEast();
    }

    int goalsAgainst(LeagueTeam team) {
        return fixture.west().equals(team) ? outcome.goalsEast() : outcome.goalsWest();
    }

    boolean involves(LeagueTeam team) {
        return fixture.west().equals(team) || fixture.east().equals(team);
    }
}
