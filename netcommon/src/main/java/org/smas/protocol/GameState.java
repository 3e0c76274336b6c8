package org.smas.protocol;

/** State of the match; wire codes in the {@code GM} piece. */
public enum GameState {
    WAITING(0), RUNNING(1), PAUSED(2), ENDED(3);

    private final int code;

    GameState(int code) {
        this.code = code;
    }

    public int code() {
        return code;
    }

    public static GameState fromCode(int code) {
        for (GameState s : values()) {
            if (s.code == code) {
                return s;
            }
        }
        throw new IllegalArgumentException("game state code " + code);
    }
}
