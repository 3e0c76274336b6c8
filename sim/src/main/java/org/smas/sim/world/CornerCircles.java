package org.smas.sim.world;

/**
 * The four invisible circular obstacles that round the corners off and keep the ball out of them
 * (DESIGN.md §3.1, corners: radius 1.0 centred at (±2.047, ±1.4396)).
 */
public final class CornerCircles {
    /** Radius of each corner circle. */
    public static final double RADIUS = 1.0;
    /** |x| of the circle centres. */
    public static final double CENTRE_X = 2.047;
    /** |y| of the circle centres. */
    public static final double CENTRE_Y = 1.4396;

    private CornerCircles() {
    }

    /**
     * Squared distance from (x, y) to the centre of the corner circle of its quadrant (the only one it can be
     * near).
     */
    public static double distance2ToNearestCentre(double x, double y) {
        double dx = Math.abs(x) - CENTRE_X;
        double dy = Math.abs(y) - CENTRE_Y;
        return dx * dx + dy * dy;
    }

    /** True when a point is inside a corner circle grown by {@code margin}. */
    public static boolean inside(double x, double y, double margin) {
        double r = RADIUS + margin;
        return distance2ToNearestCentre(x, y) < r * r;
    }

    /** x of the centre of the corner circle nearest (x, y). */
    public static double nearestCentreX(double x) {
        return x < 0 ? -CENTRE_X : CENTRE_X;
    }

    /** y of the centre of the corner circle nearest (x, y). */
    public static double nearestCentreY(double y) {
        return y < 0 ? -CENTRE_Y : CENTRE_Y;
    }
}
