package org.smas.protocol;

/** {@code GS strategy object}: a strategy for the whole team, e.g. {@code GS 5 7} = everyone assist player 7. */
public record TeamStrategy(int strategy, int object) {
}
