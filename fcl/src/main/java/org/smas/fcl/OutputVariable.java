package org.smas.fcl;

import java.util.List;

/**
 * An output of a function block: its terms, how it is accumulated and defuzzified, its
 * universe [universeMin, universeMax] (the DEFUZZIFY block's {@code RANGE}, else the span of
 * its terms) and its DEFAULT ({@code keepLast} for {@code NC}).
 */
public record OutputVariable(String name, List<Term> terms, Accumulation accumulation, DefuzzMethod method,
        double defaultValue, boolean keepLast, double universeMin, double universeMax, boolean rangeGiven) {

    public OutputVariable {
        terms = List.copyOf(terms);
    }

    /** Index of the term, or −1. */
    public int termIndex(String termName) {
        for (int i = 0; i < terms.size(); i++) {
            if (terms.get(i).name().equalsIgnoreCase(termName)) {
                return i;
            }
        }
        return -1;
    }
}
