package org.smas.coach;

import java.util.Locale;
import org.smas.protocol.Strategy;

/**
 * The standing roles the coach gives its players, by player number (id mod 5), before any goalie swap. All start
 * from the design's initial roles (goalie, backup, offside, drive ball, center); they differ in what players 1 and 4
 * play.
 */
public enum Formation {
    /** The design's roles: player 1 is the backup, holding just behind the ball. */
    DESIGN,
    /**
     * Player 1 plays sweeper instead: goal-side of the ball, on the dribbler's way to our goal. Measured on seeds
     * 1001–1100 (10 min): goal difference +1.6 a match over the design's roles (docs/PASSES.md).
     */
    SWEEPER,
    /**
     * The sweeper formation with player 4 as forward instead of center: just ahead of the ball rather than behind
     * it. Measured on seeds 1101–1300 (10 min): goal difference +1.3 a match over the sweeper formation, and the
     * driver finds the blocker with a pass about once a match (docs/COACHING.md).
     */
    FORWARD;

    /** The formation a coach plays unless told otherwise. */
    public static final Formation DEFAULT = FORWARD;

    /** The standing role of {@code robotId} at the start of a game. */
    public int initialRole(int robotId) {
        int role = Strategy.initialRole(robotId);
        if (this != DESIGN && role == Strategy.BACKUP) {
            return Strategy.SWEEPER;
        }
        return this == FORWARD && role == Strategy.CENTER ? Strategy.FORWARD : role;
    }

    public static Formation parse(String s) {
        return switch (s.toLowerCase(Locale.ROOT)) {
            case "design" -> DESIGN;
            case "sweeper" -> SWEEPER;
            case "forward" -> FORWARD;
            default -> throw new IllegalArgumentException(
                    "formation must be design, sweeper or forward, not '" + s + "'");
        };
    }
}
