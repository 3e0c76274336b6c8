package org.smas.protocol;

/** Simulator → everyone: {@code CH 1;TAG t;GM state;} when the game state changes (also carried in frames). */
public record GameStateChange(long tag, GameState state) implements Message {
    @Override
    public int channel() {
        return Channel.VISION;
    }
}
