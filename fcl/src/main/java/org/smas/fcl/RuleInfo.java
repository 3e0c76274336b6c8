package org.smas.fcl;

/**
 * A rule as written: its rule block, its label ({@code RULE 3}), its source text
 * (normalised), its weight, its line in the file, and its block's AND/OR pair and activation.
 */
public record RuleInfo(String block, String label, String text, double weight, int line, Connectives connectives,
        Activation activation) {

    /** e.g. {@code No1_3}, the naming of jFuzzyLogic's degree-of-support dumps. */
    public String qualifiedName() {
        return block + "_" + label;
    }
}
