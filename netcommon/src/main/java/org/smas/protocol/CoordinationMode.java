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

    /** {@code synchronized} or {@code sequential}, as options and summaries spell it. */
    public String label() {
        return name().toLowerCase(java.util.Locale.ROOT);
    }

    public static CoordinationMode parse(String s) {
        for (CoordinationMode m : values()) {
            if (m.label().equalsIgnoreCase(s.trim())) {
                return m;
            }
        }
        throw new IllegalArgumentException("mode must be synchronized or sequential, got '" + s + "'");
    }

    public static CoordinationMode fromCode(int code) {
        return switch (code) {
            case 1 -> SYNCHRONIZED;
            case 2 -> SEQUENTIAL;
            default -> throw new IllegalArgumentException("mode code " + code);
        };
    }
}
