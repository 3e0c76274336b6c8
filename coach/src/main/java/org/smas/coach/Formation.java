package org.smas.coach;

import java.util.Locale;
import org.smas.protocol.Strategy;

/**
 * The standing roles the coach gives its players, by player number (id mod 5), before any goalie swap. Both start
 * from the design's initial roles (goalie, backup, offside, drive ball, center); they differ in what player 1 plays.
 */
public enum Formation {
    /** The design's roles: player 1 is the backup, holding just behind the ball. */
    DESIGN,
    /**
     * Player 1 plays sweeper instead: goal-side of the ball, on the dribbler's way to our goal. Measured on seeds
     * 1001–1100 (10 min): goal difference +1.6 a match over the design's roles (docs/PASSES.md).
     */
    SWEEPER;

    /** The formation a coach plays unless told otherwise. */
    public static final Formation DEFAULT = SWEEPER;

    /** The standing role of {@code robotId} at the start of a game. */
    public int initialRole(int robotId) {
        int role = Strategy.initialRole(robotId);
        return this == SWEEPER && role == Strategy.BACKUP ? Strategy.SWEEPER : role;
    }

    public static Formation parse(String s) {
        return switch (s.toLowerCase(Locale.ROOT)) {
            case "design" -> DESIGN;
            case "sweeper" -> SWEEPER;
            default -> throw new IllegalArgumentException("formation must be design or sweeper, not '" + s + "'");
        };
    }
}
