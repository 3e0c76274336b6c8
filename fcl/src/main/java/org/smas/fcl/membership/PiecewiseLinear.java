package org.smas.fcl.membership;

import java.util.Arrays;

/**
 * A term given by points (x, μ), interpolated linearly; before the first point and after
 * the last one μ keeps the end value. Equal x values make a vertical step.
 */
public final class PiecewiseLinear implements Membership {
    private final double[] xs;
    private final double[] ys;

    /** Points must be sorted by x (non-decreasing), μ in [0, 1]; the caller checks. */
    public PiecewiseLinear(double[] xs, double[] ys) {
        if (xs.length == 0 || xs.length != ys.length) {
            throw new IllegalArgumentException("need the same positive number of x and y values");
        }
        this.xs = xs.clone();
        this.ys = ys.clone();
    }

    @Override
    public double degree(double in) {
        int n = xs.length;
        if (in <= xs[0]) {
            return ys[0];
        }
        if (in > xs[n - 1]) {
            return ys[n - 1];
        }
        for (int i = 1; i < n; i++) {
            if (in <= xs[i]) {
                return ys[i - 1] + (ys[i] - ys[i - 1]) * ((in - xs[i - 1]) / (xs[i] - xs[i - 1]));
            }
        }
        return Double.NaN; // only a NaN input gets here
    }

    public int size() {
        return xs.length;
    }

    public double x(int i) {
        return xs[i];
    }

    public double y(int i) {
        return ys[i];
    }

    public double[] xs() {
        return xs.clone();
    }

    public double[] ys() {
        return ys.clone();
    }

    @Override
    public double universeMin() {
        return xs[0];
    }

    @Override
    public double universeMax() {
        return xs[xs.length - 1];
    }

    @Override
    public PiecewiseLinear asPiecewiseLinear() {
        return this;
    }

    @Override
    public String toFcl() {
        StringBuilder sb = new StringBuilder();
        for (int i = 0; i < xs.length; i++) {
            if (i > 0) {
                sb.append(' ');
            }
            sb.append('(').append(Membership.num(xs[i])).append(", ").append(Membership.num(ys[i])).append(')');
        }
        return sb.toString();
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof PiecewiseLinear p && Arrays.equals(xs, p.xs) && Arrays.equals(ys, p.ys);
    }

    @Override
    public int hashCode() {
        return 31 * Arrays.hashCode(xs) + Arrays.hashCode(ys);
    }

    @Override
    public String toString() {
        return toFcl();
    }
}
