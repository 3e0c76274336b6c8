package org.smas.match.league;

/** A fixture that was not played to its end, and why. */
record Failure(Fixture fixture, String reason) {
}
