package org.smas.fcl.compat;

import org.smas.fcl.CompiledBlock;
import org.smas.fcl.FuzzyEvaluator;

/** A live view of one variable, shaped like jFuzzyLogic's {@code Variable}. */
public class FisVariable {
    private final FuzzyEvaluator evaluator;
    private final boolean output;
    private final int index;
    private final String name;

    FisVariable(FuzzyEvaluator evaluator, boolean output, int index, String name) {
        this.evaluator = evaluator;
        this.output = output;
        this.index = index;
        this.name = name;
    }

    public String getName() {
        return name;
    }

    public boolean isInput() {
        return !output;
    }

    public boolean isOutput() {
        return output;
    }

    /** The input's value, or the output's value after the last evaluation. */
    public double getValue() {
        return output ? evaluator.output(index) : evaluator.input(index);
    }

    /** jFuzzyLogic's name for an output's value. */
    public double getLatestDefuzzifiedValue() {
        return getValue();
    }

    /**
     * μ of the named term at the variable's current value (jFuzzyLogic 3's
     * {@code getVariable(v).getMembership(term)}); for an output, at its last defuzzified value.
     */
    public double getMembership(String termName) {
        CompiledBlock b = evaluator.block();
        java.util.List<org.smas.fcl.Term> terms = output ? b.outputs().get(index).terms() : b.inputs().get(index).terms();
        for (int k = 0; k < terms.size(); k++) {
            if (terms.get(k).name().equalsIgnoreCase(termName)) {
                return output ? terms.get(k).membership().degree(getValue()) : evaluator.termDegree(index, k);
            }
        }
        throw new IllegalArgumentException(name + " has no term '" + termName + "'");
    }

    public void setValue(double value) {
        if (output) {
            throw new IllegalStateException(name + " is an output");
        }
        evaluator.setInput(index, value);
    }

    @Override
    public String toString() {
        return name + " = " + getValue();
    }
}
