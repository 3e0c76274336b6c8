package org.smas.fcl.membership;

/** {@code gbell a b mean}: 1 / (1 + |(x − mean)/a|^(2b)); universe mean ± 4a. */
public record GeneralizedBell(double a, double b, double mean) implements Membership {

    public GeneralizedBell {
        if (!(a > 0) || !(b > 0)) {
            throw new IllegalArgumentException("gbell needs positive a and b");
        }
    }

    @Override
    public double degree(double in) {
        double t = StrictMath.abs((in - mean) / a);
        return 1.0 / (1.0 + StrictMath.pow(t, 2.0 * b));
    }

    @Override
    public double universeMin() {
        return mean - 4.0 * a;
    }

    @Override
    public double universeMax() {
        return mean + 4.0 * a;
    }

    @Override
    public PiecewiseLinear asPiecewiseLinear() {
        return null;
    }

    @Override
    public String toFcl() {
        return "gbell " + Membership.num(a) + " " + Membership.num(b) + " " + Membership.num(mean);
    }
}
