package org.smas.fcl.compat;

import java.util.HashMap;
import java.util.Map;

import org.smas.fcl.FunctionBlock;
import org.smas.fcl.FuzzyEvaluator;

/** A function block with its evaluation state, shaped like jFuzzyLogic's {@code FunctionBlock}. */
public final class FisBlock {
    private final FuzzyEvaluator evaluator;
    private final Map<String, FisVariable> variables = new HashMap<>();

    FisBlock(FuzzyEvaluator evaluator) {
        this.evaluator = evaluator;
    }

    public String getName() {
        return evaluator.block().name();
    }

    public FunctionBlock block() {
        return evaluator.block();
    }

    public FuzzyEvaluator evaluator() {
        return evaluator;
    }

    public void setVariable(String name, double value) {
        evaluator.setVariable(name, value);
    }

    public void evaluate() {
        evaluator.evaluate();
    }

    public FisVariable getVariable(String name) {
        FisVariable v = variables.get(name);
        if (v == null) {
            FunctionBlock b = evaluator.block();
            boolean output = b.outputs().stream().anyMatch(o -> o.name().equalsIgnoreCase(name));
            int index = output ? b.outputIndex(name) : b.inputIndex(name);
            v = new FisVariable(evaluator, output, index, output ? b.outputs().get(index).name() : b.inputs().get(index).name());
            variables.put(name, v);
        }
        return v;
    }
}
