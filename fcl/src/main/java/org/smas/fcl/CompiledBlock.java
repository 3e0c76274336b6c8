package org.smas.fcl;

import java.util.List;
import java.util.stream.Collectors;

import org.smas.fcl.engine.OutputModel;
import org.smas.fcl.engine.RuleProgram;

/**
 * One compiled {@code FUNCTION_BLOCK}: immutable and safe to share between threads. Each
 * thread evaluates through its own {@link FuzzyEvaluator} from {@link #newEvaluator()}.
 */
public final class CompiledBlock {
    private final String name;
    private final String fileName;
    private final List<InputVariable> inputs;
    private final List<OutputVariable> outputs;
    private final List<RuleInfo> rules;
    private final List<String> warnings;
    private final RuleProgram program;
    private final OutputModel[] outputModels;

    CompiledBlock(String name, String fileName, List<InputVariable> inputs, List<OutputVariable> outputs,
            List<RuleInfo> rules, List<String> warnings, RuleProgram program) {
        this.name = name;
        this.fileName = fileName;
        this.inputs = List.copyOf(inputs);
        this.outputs = List.copyOf(outputs);
        this.rules = List.copyOf(rules);
        this.warnings = List.copyOf(warnings);
        this.program = program;
        this.outputModels = new OutputModel[outputs.size()];
        for (int o = 0; o < outputModels.length; o++) {
            outputModels[o] = new OutputModel(outputs.get(o));
        }
    }

    public String name() {
        return name;
    }

    /** The file (or resource) the block was loaded from. */
    public String fileName() {
        return fileName;
    }

    public List<InputVariable> inputs() {
        return inputs;
    }

    public List<OutputVariable> outputs() {
        return outputs;
    }

    /** All rules of all rule blocks, in file order (the index used by {@link FuzzyEvaluator#ruleDegree}). */
    public List<RuleInfo> rules() {
        return rules;
    }

    /** Things that load but deserve a look (no ACCU, conflicting AND/OR lines, unparenthesised AND/OR, ...). */
    public List<String> warnings() {
        return warnings;
    }

    /** Index of the input (names are not case sensitive). */
    public int inputIndex(String inputName) {
        for (int i = 0; i < inputs.size(); i++) {
            if (inputs.get(i).name().equalsIgnoreCase(inputName)) {
                return i;
            }
        }
        throw new IllegalArgumentException("function block " + name + " has no input '" + inputName + "' (inputs: "
                + inputs.stream().map(InputVariable::name).collect(Collectors.joining(", ")) + ")");
    }

    /** Index of the output (names are not case sensitive). */
    public int outputIndex(String outputName) {
        int o = findOutput(outputName);
        if (o < 0) {
            throw new IllegalArgumentException("function block " + name + " has no output '" + outputName
                    + "' (outputs: " + outputs.stream().map(OutputVariable::name).collect(Collectors.joining(", "))
                    + ")");
        }
        return o;
    }

    int findInput(String inputName) {
        for (int i = 0; i < inputs.size(); i++) {
            if (inputs.get(i).name().equalsIgnoreCase(inputName)) {
                return i;
            }
        }
        return -1;
    }

    int findOutput(String outputName) {
        for (int o = 0; o < outputs.size(); o++) {
            if (outputs.get(o).name().equalsIgnoreCase(outputName)) {
                return o;
            }
        }
        return -1;
    }

    /** A new evaluator with exact defuzzification. */
    public FuzzyEvaluator newEvaluator() {
        return new FuzzyEvaluator(this, CogMode.EXACT);
    }

    public FuzzyEvaluator newEvaluator(CogMode mode) {
        return new FuzzyEvaluator(this, mode);
    }

    RuleProgram program() {
        return program;
    }

    OutputModel outputModel(int o) {
        return outputModels[o];
    }

    @Override
    public String toString() {
        return "FUNCTION_BLOCK " + name + " (" + inputs.size() + " inputs, " + outputs.size() + " outputs, "
                + rules.size() + " rules)";
    }
}
