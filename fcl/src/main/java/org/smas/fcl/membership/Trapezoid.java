package org.smas.fcl.membership;

/** {@code trape a b c d}: 0 outside [a, d], 1 on [b, c], linear in between. */
public record Trapezoid(double a, double b, double c, double d) implements Membership {

    public Trapezoid {
        if (!(a <= b && b <= c && c <= d)) {
            throw new IllegalArgumentException("trape needs a <= b <= c <= d");
        }
    }

    @Override
    public double degree(double in) {
        if (Double.isNaN(in)) {
            return Double.NaN;
        }
        if (in < a || in > d) {
            return 0;
        }
        if (in >= b && in <= c) {
            return 1.0;
        }
        if (in < b) {
            return (in - a) / (b - a);
        }
        return 1 - ((in - c) / (d - c));
    }

    @Override
    public double universeMin() {
        return a;
    }

    @Override
    public double universeMax() {
        return d;
    }

    @Override
    public PiecewiseLinear asPiecewiseLinear() {
        return new PiecewiseLinear(new double[] {a, a, b, c, d, d},
                new double[] {0, a == b ? 1 : 0, 1, 1, c == d ? 1 : 0, 0});
    }

    @Override
    public String toFcl() {
        return "trape " + Membership.num(a) + " " + Membership.num(b) + " " + Membership.num(c) + " " + Membership.num(d);
    }
}
