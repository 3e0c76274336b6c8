package org.smas.geom;

/** Angle arithmetic in radians. */
public final class Angles {
    public static final double TWO_PI = 2 * Math.PI;

    private Angles() {
    }

    /** Normalised to (−π, π]. */
    public static double normalize(double a) {
        double r = a % TWO_PI;
        if (r > Math.PI) {
            r -= TWO_PI;
        } else if (r <= -Math.PI) {
            r += TWO_PI;
        }
        return r;
    }

    /** Normalised to [0, 2π), the form headings take on the wire and in TeamBots. */
    public static double positive(double a) {
        double r = a % TWO_PI;
        if (r < 0) {
            r += TWO_PI;
        }
        return r == TWO_PI ? 0 : r;
    }

    /** Shortest signed turn from {@code from} to {@code to}, in (−π, π]. */
    public static double difference(double to, double from) {
        return normalize(to - from);
    }

    public static double degrees(double rad) {
        return rad * (180.0 / Math.PI);
    }

    public static double radians(double deg) {
        return deg * (Math.PI / 180.0);
    }
}
