package org.smas.fcl.membership;

/** {@code trian a b c}: rises from a to b, falls to c, and is 0 outside [a, c]. */
public record Triangle(double a, double b, double c) implements Membership {

    public Triangle {
        if (!(a <= b && b <= c)) {
            throw new IllegalArgumentException("trian needs a <= b <= c");
        }
    }

    @Override
    public double degree(double in) {
        if (Double.isNaN(in)) {
            return Double.NaN;
        }
        if (in < a || in > c) {
            return 0;
        }
        if (in == b) {
            return 1.0;
        }
        if (in < b) {
            return (in - a) / (b - a);
        }
        return 1 - ((in - b) / (c - b));
    }

    @Override
    public double universeMin() {
        return a;
    }

    @Override
    public double universeMax() {
        return c;
    }

    @Override
    public PiecewiseLinear asPiecewiseLinear() {
        return new PiecewiseLinear(new double[] {a, a, b, c, c}, new double[] {0, a == b ? 1 : 0, 1, b == c ? 1 : 0, 0});
    }

    @Override
    public String toFcl() {
        return "trian " + Membership.num(a) + " " + Membership.num(b) + " " + Membership.num(c);
    }
}
