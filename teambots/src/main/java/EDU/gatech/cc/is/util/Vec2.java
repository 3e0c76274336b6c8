package EDU.gatech.cc.is.util;

import java.io.Serializable;

/**
 * A 2-D vector kept in Cartesian (x, y) and polar (r, t) form at once, in four public mutable fields
 * (TeamBots 2.0e semantics). Every setter, {@link #add} and {@link #sub} keep the four in agreement;
 * {@code add}/{@code sub} work from x and y, so a team that writes a field directly and then adds gets the
 * rebuilt polar form. Lengths are {@code sqrt(x*x + y*y)} (not {@code hypot}: exact replay depends on it).
 * Trigonometry goes through {@link StrictMath} so that matches are the same bit for bit on every JVM.
 */
public class Vec2 implements Cloneable, Serializable {
    private static final long serialVersionUID = 1L;

    public static final double PI = Math.PI;
    public static final double PI2 = 2 * Math.PI;

    public double x;
    public double y;
    public double t;
    public double r;

    /** The unit vector (1, 0) — not the zero vector. */
    public Vec2() {
        x = 1;
        y = 0;
        t = 0;
        r = 1;
    }

    public Vec2(double x, double y) {
        this.x = x;
        this.y = y;
        r = Math.sqrt(x * x + y * y);
        t = StrictMath.atan2(y, x);
    }

    public Vec2(Vec2 v) {
        x = v.x;
        y = v.y;
        t = v.t;
        r = v.r;
    }

    public void setx(double v) {
        x = v;
        polarFromCartesian();
    }

    public void sety(double v) {
        y = v;
        polarFromCartesian();
    }

    /** Sets the angle, wrapped into [0, 2π]; x and y follow from the kept length. */
    public void sett(double v) {
        t = v;
        while (t > PI2) {
            t -= PI2;
        }
        while (t < 0) {
            t += PI2;
        }
        x = r * StrictMath.cos(t);
        y = r * StrictMath.sin(t);
    }

    /** Sets the length keeping the angle; a negative length turns the vector round and keeps |v|. */
    public void setr(double v) {
        r = v;
        x = r * StrictMath.cos(t);
        y = r * StrictMath.sin(t);
        if (v < 0) {
            t += PI;
            while (t >= PI2) {
                t -= PI2;
            }
            while (t < 0) {
                t += PI2;
            }
            r = Math.abs(v);
        }
    }

    /** The same as {@link #setr}. */
    public void normalize(double v) {
        setr(v);
    }

    public void add(Vec2 v) {
        x += v.x;
        y += v.y;
        polarFromCartesian();
    }

    public void sub(Vec2 v) {
        x -= v.x;
        y -= v.y;
        polarFromCartesian();
    }

    /** Turns by {@code a} radians (the angle then lies in [0, 2π]). */
    public void rotate(double a) {
        sett(t + a);
    }

    private void polarFromCartesian() {
        r = Math.sqrt(x * x + y * y);
        if (r > 0) {
            t = StrictMath.atan2(y, x);
        }
    }

    @Override
    public Object clone() {
        return new Vec2(this);
    }

    @Override
    public String toString() {
        return "(" + x + "," + y + ")";
    }
}
