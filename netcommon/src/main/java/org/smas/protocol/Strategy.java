package org.smas.protocol;

/**
 * Strategy (role) codes of {@code ID} and {@code GS} pieces. 0, 3, 5 are fixed by the design; the others
 * are the project's (documented in docs/PROTOCOL.md).
 */
public final class Strategy {
    /** Player: goalie; object = area guarded (0 = our goal area). */
    public static final int GOALIE = 0;
    /** Player: backup, holds behind the ball. */
    public static final int BACKUP = 1;
    /** Player: offside, blocks their goalie. */
    public static final int OFFSIDE = 2;
    /** Player: pass to robot {@code object}. */
    public static final int PASS = 3;
    /** Player: drive the ball to their goal. */
    public static final int DRIVE_BALL = 4;
    /** Player: catch the pass from robot {@code object}. */
    public static final int CATCH_PASS = 5;
    /** Player: center, waits for a fast break. */
    public static final int CENTER = 6;
    /** Player: sweeper, stays goal-side of the ball on its line to our goal (a role the coach hands out). */
    public static final int SWEEPER = 7;
    /** Player: forward, leads the attack just ahead of the ball (a role the coach hands out). */
    public static final int FORWARD = 8;

    /** Team: no team strategy, everyone plays their own role. */
    public static final int TEAM_NONE = 0;
    /** Team: assist player {@code object}. */
    public static final int TEAM_ASSIST = 5;

    private Strategy() {
    }

    public static boolean isPlayerStrategy(int s) {
        return s >= GOALIE && s <= FORWARD;
    }

    public static boolean isTeamStrategy(int s) {
        return s == TEAM_NONE || s == TEAM_ASSIST;
    }

    /** Initial role by player number (id mod 5): goalie, backup, offside, drive ball, center. */
    public static int initialRole(int robotId) {
        return switch (robotId % 5) {
            case 0 -> GOALIE;
            case 1 -> BACKUP;
            case 2 -> OFFSIDE;
            case 3 -> DRIVE_BALL;
            default -> CENTER;
        };
    }

    public static String name(int s) {
        return switch (s) {
            case GOALIE -> "goalie";
            case BACKUP -> "backup";
            case OFFSIDE -> "offside";
            case PASS -> "pass";
            case DRIVE_BALL -> "drive-ball";
            case CATCH_PASS -> "catch-pass";
            case CENTER -> "center";
            case SWEEPER -> "sweeper";
            case FORWARD -> "forward";
            default -> "strategy-" + s;
        };
    }
}
