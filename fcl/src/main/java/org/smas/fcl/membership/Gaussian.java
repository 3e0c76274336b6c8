package org.smas.fcl.membership;

/** {@code gauss mean sigma}: exp(−(x−mean)² / 2σ²); universe mean ± 4σ. */
public record Gaussian(double mean, double sigma) implements Membership {

    public Gaussian {
        if (!(sigma > 0)) {
            throw new IllegalArgumentException("gauss needs a positive standard deviation");
        }
    }

    @Override
    public double degree(double in) {
        return StrictMath.exp(-(in - mean) * (in - mean) / (2 * sigma * sigma));
    }

    @Override
    public double universeMin() {
        return mean - 4.0 * sigma;
    }

    @Override
    public double universeMax() {
        return mean + 4.0 * sigma;
    }

    @Override
    public PiecewiseLinear asPiecewiseLinear() {
        return null;
    }

    @Override
    public String toFcl() {
        return "gauss " + Membership.num(mean) + " " + Membership.num(sigma);
    }
}
