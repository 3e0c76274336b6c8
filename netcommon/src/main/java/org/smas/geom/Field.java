package org.smas.geom;

/**
 * The soccer field (DESIGN.md §3, TeamBots SoccerBots): origin at the centre, +x east, +y north.
 * The west team defends x = −{@link #HALF_LENGTH} and attacks towards +x.
 */
public final class Field {
    /** Field length between the end walls (TeamBots walls at x = ±1.37). */
    public static final double LENGTH = 2.74;
    /** Field width between the side walls (TeamBots walls at y = ±0.7625; the design's 1.465 is a misprint). */
    public static final double WIDTH = 1.525;
    public static final double HALF_LENGTH = LENGTH / 2;
    public static final double HALF_WIDTH = WIDTH / 2;
    /** Goal mouth width (0.5); a goal counts when the ball centre crosses the line with |y| below half of it. */
    public static final double GOAL_WIDTH = 0.5;
    public static final double GOAL_HALF_WIDTH = GOAL_WIDTH / 2;
    /** Goal depth, drawn only (TeamBots). */
    public static final double GOAL_DEPTH = 0.10;
    public static final double ROBOT_RADIUS = 0.06;
    public static final double BALL_RADIUS = 0.02;
    /** Screen scale of the original control panel. */
    public static final double PIXELS_PER_UNIT = 182.48;

    /** Centre of the west goal, which the west team defends. */
    public static final Vec2 WEST_GOAL = new Vec2(-HALF_LENGTH, 0);
    /** Centre of the east goal, which the west team attacks. */
    public static final Vec2 EAST_GOAL = new Vec2(HALF_LENGTH, 0);

    private Field() {
    }

    /** Upper (north) post of the goal at {@code goalX}. */
    public static Vec2 upperPost(double goalX) {
        return new Vec2(goalX, GOAL_HALF_WIDTH);
    }

    /** Lower (south) post of the goal at {@code goalX}. */
    public static Vec2 lowerPost(double goalX) {
        return new Vec2(goalX, -GOAL_HALF_WIDTH);
    }

    public static boolean inside(double x, double y) {
        return Math.abs(x) <= HALF_LENGTH && Math.abs(y) <= HALF_WIDTH;
    }
}
