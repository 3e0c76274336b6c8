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

    /** By code; values() would clone an array on every call. */
    private static final GameState[] BY_CODE = values();

    public static GameState fromCode(int code) {
        if (code < 0 || code >= BY_CODE.length || BY_CODE[code].code != code) {
            throw new IllegalArgumentException("game state code " + code);
        }
        return BY_CODE[code];
    }

    /** The highest code in use. */
    public static int maxCode() {
        return BY_CODE.length - 1;
    }
}
