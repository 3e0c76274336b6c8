package org.smas.fcl;

/** How continuous outputs are defuzzified. */
public enum CogMode {
    /** The analytic centroid (and maxima) of the piecewise-linear output set. */
    EXACT,
    /** jFuzzyLogic's numeric sampling (1000 points), matching its results bit for bit. */
    JFL
}
