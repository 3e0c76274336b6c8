package org.smas.protocol;

/** How RCSs act (DESIGN.md §1): on every frame with the latest instruction, or only on instructions. Wire codes 1, 2. */
public enum CoordinationMode {
    SYNCHRONIZED(1), SEQUENTIAL(2);

    private final int code;

    CoordinationMode(int code) {
        this.code = code;
    }

    public int code() {
        return code;
    }

    public static CoordinationMode fromCode(int code) {
        return switch (code) {
            case 1 -> SYNCHRONIZED;
            case 2 -> SEQUENTIAL;
            default -> throw new IllegalArgumentException("mode code " + code);
        };
    }
}
