package org.smas.fcl;

/** {@code ACT}: how a rule's degree of support shapes its consequent term. */
public enum Activation {
    /** Clips the term at the degree. */
    MIN,
    /** Scales the term by the degree. */
    PROD;

    public double apply(double degree, double membership) {
        return this == MIN ? Math.min(degree, membership) : degree * membership;
    }
}
