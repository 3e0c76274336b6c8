package org.smas.fcl.membership;

/** {@code sigm gain center}: 1 / (1 + exp(−gain·(x − center))); universe center ± 9/|gain|. */
public record Sigmoid(double gain, double center) implements Membership {

    public Sigmoid {
        if (gain == 0 || Double.isNaN(gain)) {
            throw new IllegalArgumentException("sigm needs a non-zero gain");
        }
    }

    @Override
    public double degree(double in) {
        return 1.0 / (1.0 + StrictMath.exp(-gain * (in - center)));
    }

    @Override
    public double universeMin() {
        return center - 9.0 / Math.abs(gain);
    }

    @Override
    public double universeMax() {
        return center + 9.0 / Math.abs(gain);
    }

    @Override
    public PiecewiseLinear asPiecewiseLinear() {
        return null;
    }

    @Override
    public String toFcl() {
        return "sigm " + Membership.num(gain) + " " + Membership.num(center);
    }
}
