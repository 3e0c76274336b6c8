package org.smas.coach.formation;

import java.util.Locale;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.Strategy;

/**
 * The standing roles the coach gives its players, by player number (id mod 5), before any goalie swap. All start
 * from the design's initial roles (goalie, backup, offside, drive ball, center); they differ in what players 1 and 4
 * play.
 */
public enum Formation {
    /** The design's roles: player 1 is the backup, holding just behind the ball, player 4 the center. */
    DESIGN(Strategy.BACKUP, Strategy.CENTER),
    /**
     * Player 1 plays sweeper instead: goal-side of the ball, on the dribbler's way to our goal. Measured on seeds
     * 1001–1100 (10 min): goal difference +1.6 a match over the design's roles (docs/COACHING.md).
     */
    SWEEPER(Strategy.SWEEPER, Strategy.CENTER),
    /**
     * The sweeper formation with player 4 as forward instead of center: just ahead of the ball rather than behind
     * it. Measured (10 min): goal difference +1.3 a match over the sweeper formation on the tuning seeds 1101–1300,
     * +0.95, −0.04 and +0.75 on three other ranges; the driver finds the blocker with a pass about once a match
     * (docs/COACHING.md).
     */
    FORWARD(Strategy.SWEEPER, Strategy.FORWARD),
    /**
     * The forward formation, switched to the design's roles while the opponents mark our players man to man
     * ({@link MarkingWatch}): marked, the forward and the sweeper only stand beside their markers. Measured against
     * the ManMarking TeamBots team (seeds 30001–30100, 10 min): 64 wins in 100 with the design's roles, 38 with the
     * forward formation; against FastBreak and DMod the forward formation is the better one
     * (docs/COACHING.md).
     */
    ADAPTIVE(Strategy.SWEEPER, Strategy.FORWARD);

    /** The formation a coach plays unless told otherwise. */
    public static final Formation DEFAULT = ADAPTIVE;

    private final int player1;
    private final int player4;

    Formation(int player1, int player4) {
        this.player1 = player1;
        this.player4 = player4;
    }

    /** The standing role of {@code robotId} at the start of a game. */
    public int initialRole(int robotId) {
        return switch (ObjectIds.playerNumber(robotId)) {
            case 1 -> player1;
            case 4 -> player4;
            default -> Strategy.initialRole(robotId);
        };
    }

    /** Player 1's role (the design's backup, or the sweeper). */
    public int player1() {
        return player1;
    }

    /** Player 4's role (the design's center, or the forward). */
    public int player4() {
        return player4;
    }

    /** Whether the coach changes the roles with the opponents' play ({@link #ADAPTIVE}). */
    public boolean adapts() {
        return this == ADAPTIVE;
    }

    /** What an adapting formation plays against man-marking opponents. */
    public Formation againstMarking() {
        return adapts() ? DESIGN : this;
    }

    public static Formation parse(String s) {
        return switch (s.toLowerCase(Locale.ROOT)) {
            case "design" -> DESIGN;
            case "sweeper" -> SWEEPER;
            case "forward" -> FORWARD;
            case "adaptive" -> ADAPTIVE;
            default -> throw new IllegalArgumentException(
                    "formation must be design, sweeper, forward or adaptive, not '" + s + "'");
        };
    }
}
