package org.smas.fcl;

import java.util.Arrays;

import org.smas.fcl.engine.ActivatedSet;
import org.smas.fcl.engine.ExactDefuzzifier;
import org.smas.fcl.engine.OutputModel;
import org.smas.fcl.engine.RuleProgram;
import org.smas.fcl.engine.SampledDefuzzifier;

/**
 * Evaluates one {@link CompiledBlock}; holds the inputs, outputs and scratch of one thread.
 * Not thread-safe: create one per thread (cheap). The index methods ({@link #setInput},
 * {@link #evaluate}, {@link #output}) allocate nothing and look nothing up by name (input terms with
 * parameters given by variables excepted: they build their shape at each evaluation).
 */
public final class FuzzyEvaluator {
    private final CompiledBlock block;
    private final CogMode mode;
    private final RuleProgram program;
    private final double[] inputs;
    private final double[] outputs;
    private final double[] memberships;
    private final double[] degrees;
    private final double[] stack;
    private final ActivatedSet[] sets;
    private final ExactDefuzzifier[] exact;
    private final SampledDefuzzifier[] sampled;
    private final OutputVariable[] outputVariables;
    private final int[] consRule;
    private final int[] consOutput;
    private final int[] consTerm;
    private final boolean[] consProduct;

    FuzzyEvaluator(CompiledBlock block, CogMode mode) {
        this.block = block;
        this.mode = mode;
        this.program = block.program();
        int nOut = block.outputs().size();
        this.inputs = new double[block.inputs().size()];
        this.outputs = new double[nOut];
        Arrays.fill(outputs, Double.NaN);
        this.memberships = new double[program.slots()];
        this.degrees = new double[program.rules()];
        this.stack = new double[Math.max(1, program.maxStack())];
        this.sets = new ActivatedSet[nOut];
        this.exact = new ExactDefuzzifier[nOut];
        this.sampled = new SampledDefuzzifier[nOut];
        this.outputVariables = new OutputVariable[nOut];
        for (int o = 0; o < nOut; o++) {
            OutputModel model = block.outputModel(o);
            OutputVariable v = block.outputs().get(o);
            outputVariables[o] = v;
            sets[o] = new ActivatedSet(v.terms().size(), v.accumulation(), program.consequentsOf(o));
            sets[o].bindInputs(inputs);
            if (mode == CogMode.EXACT) {
                exact[o] = new ExactDefuzzifier(model, sets[o].capacity());
            } else {
                sampled[o] = new SampledDefuzzifier(model, sets[o].capacity());
            }
        }
        this.consRule = program.consequentRules();
        this.consOutput = program.consequentOutputs();
        this.consTerm = program.consequentTerms();
        this.consProduct = program.consequentProducts();
    }

    public CompiledBlock block() {
        return block;
    }

    public CogMode mode() {
        return mode;
    }

    public void setInput(int input, double value) {
        inputs[input] = value;
    }

    public double input(int input) {
        return inputs[input];
    }

    /** Fires all rules and defuzzifies every output. */
    public void evaluate() {
        program.degrees(inputs, memberships, degrees, stack);
        final ActivatedSet[] sets = this.sets;
        for (ActivatedSet s : sets) {
            s.clear();
        }
        final int[] consRule = this.consRule;
        for (int c = 0; c < consRule.length; c++) {
            sets[consOutput[c]].add(consTerm[c], consProduct[c], degrees[consRule[c]]);
        }
        for (int o = 0; o < sets.length; o++) {
            ActivatedSet s = sets[o];
            s.seal();
            double v = s.invalid() ? Double.NaN
                    : mode == CogMode.EXACT ? exact[o].defuzzify(s) : sampled[o].defuzzify(s);
            if (v == v) {
                outputs[o] = v;
            } else if (!outputVariables[o].keepLast()) {
                outputs[o] = outputVariables[o].defaultValue();
            } // NC: keep the previous value (NaN before anything ever fired)
        }
    }

    /** The defuzzified output of the last {@link #evaluate()}. */
    public double output(int output) {
        return outputs[output];
    }

    /** The degree of support of rule r (index into {@link CompiledBlock#rules()}) in the last evaluation. */
    public double ruleDegree(int rule) {
        return degrees[rule];
    }

    /** μ of term t of input i at the input's current value (parameters given by variables read the current inputs). */
    public double termDegree(int input, int term) {
        org.smas.fcl.membership.Membership m = block.inputs().get(input).terms().get(term).membership();
        return m instanceof org.smas.fcl.membership.ParametricTerm pt ? pt.degree(inputs[input], inputs)
                : m.degree(inputs[input]);
    }

    /** Sets an input by name. */
    public void setVariable(String name, double value) {
        inputs[block.inputIndex(name)] = value;
    }

    /** Reads an input or output by name. */
    public double getVariable(String name) {
        int o = block.findOutput(name);
        if (o >= 0) {
            return outputs[o];
        }
        int i = block.findInput(name);
        if (i >= 0) {
            return inputs[i];
        }
        throw new IllegalArgumentException("function block " + block.name() + " has no variable '" + name + "'");
    }

    /** Forgets kept ({@code NC}) outputs and inputs. */
    public void reset() {
        Arrays.fill(inputs, 0.0);
        Arrays.fill(outputs, Double.NaN);
    }
}
