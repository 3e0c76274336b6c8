package org.smas.fcl;

/** {@code ACCU}: how the activated terms of one output combine. */
public enum Accumulation {
    MAX,
    /** Unbounded sum (the set may exceed 1). */
    SUM,
    /** Sum bounded at 1. */
    BSUM;

    public double combine(double acc, double value) {
        return switch (this) {
            case MAX -> Math.max(acc, value);
            case SUM -> acc + value;
            case BSUM -> Math.min(1, acc + value);
        };
    }
}
