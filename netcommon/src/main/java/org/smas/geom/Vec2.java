package org.smas.geom;

/**
 * A 2D vector in field units, TeamBots style: cartesian {@code x}, {@code y} plus the polar
 * length {@link #r()} and angle {@link #t()} so that behaviour code reads like geometry
 * ("the ball is {@code ball.r()} away at bearing {@code ball.t()}").
 *
 * <p>Immutable. Angles are radians counter-clockwise from +x. Trigonometry uses
 * {@link StrictMath} so results match across machines bit for bit.
 */
public record Vec2(double x, double y) {

    public static final Vec2 ZERO = new Vec2(0, 0);

    /** A vector of length {@code r} at angle {@code t}. */
    public static Vec2 polar(double r, double t) {
        return new Vec2(r * StrictMath.cos(t), r * StrictMath.sin(t));
    }

    /** Length. */
    public double r() {
        return StrictMath.hypot(x, y);
    }

    /** Angle in (−π, π]; 0 for the zero vector. */
    public double t() {
        return StrictMath.atan2(y, x);
    }

    public double r2() {
        return x * x + y * y;
    }

    public Vec2 plus(Vec2 o) {
        return new Vec2(x + o.x, y + o.y);
    }

    public Vec2 minus(Vec2 o) {
        return new Vec2(x - o.x, y - o.y);
    }

    public Vec2 times(double k) {
        return new Vec2(x * k, y * k);
    }

    public Vec2 negate() {
        return new Vec2(-x, -y);
    }

    /** Same direction, length {@code len}; the zero vector stays zero. */
    public Vec2 withLength(double len) {
        double r = r();
        return r == 0 ? ZERO : new Vec2(x * len / r, y * len / r);
    }

    /** Unit vector (zero stays zero). */
    public Vec2 unit() {
        return withLength(1);
    }

    /** Rotated counter-clockwise by {@code a} radians. */
    public Vec2 rotate(double a) {
        double c = StrictMath.cos(a), s = StrictMath.sin(a);
        return new Vec2(x * c - y * s, x * s + y * c);
    }

    public double dot(Vec2 o) {
        return x * o.x + y * o.y;
    }

    /** z component of the 3D cross product: positive when {@code o} is counter-clockwise of this. */
    public double cross(Vec2 o) {
        return x * o.y - y * o.x;
    }

    public double distance(Vec2 o) {
        return StrictMath.hypot(x - o.x, y - o.y);
    }

    /** Mirror through the field centre (east team's view of the field). */
    public Vec2 mirrored() {
        return new Vec2(-x, -y);
    }
}
