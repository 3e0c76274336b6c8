package org.smas.fcl.membership;

/** {@code singleton v}: 1 at exactly v, else 0. Output singletons need {@code METHOD : COGS}. */
public record Singleton(double value) implements Membership {

    @Override
    public double degree(double in) {
        if (Double.isNaN(in)) {
            return Double.NaN;
        }
        return in == value ? 1.0 : 0.0;
    }

    @Override
    public double universeMin() {
        return value;
    }

    @Override
    public double universeMax() {
        return value;
    }

    @Override
    public PiecewiseLinear asPiecewiseLinear() {
        return null;
    }

    @Override
    public String toFcl() {
        return "singleton " + Membership.num(value);
    }
}
