package org.smas.protocol;

/** {@code ID id strategy object}: a strategy for one player, e.g. {@code ID 9 3 7} = player 9 passes to 7. */
public record PlayerInstruction(int robotId, int strategy, int object) {
}
