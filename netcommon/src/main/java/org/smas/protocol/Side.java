package org.smas.protocol;

/** A team's side. West defends x = −1.37 and attacks +x. Wire codes 1 (west) and 2 (east). */
public enum Side {
    WEST(1), EAST(2);

    private final int code;

    Side(int code) {
        this.code = code;
    }

    public int code() {
        return code;
    }

    public Side other() {
        return this == WEST ? EAST : WEST;
    }

    /** +1 for west (attacks towards +x), −1 for east. */
    public double attackSign() {
        return this == WEST ? 1 : -1;
    }

    public static Side fromCode(int code) {
        return switch (code) {
            case 1 -> WEST;
            case 2 -> EAST;
            default -> throw new IllegalArgumentException("side code " + code);
        };
    }
}
