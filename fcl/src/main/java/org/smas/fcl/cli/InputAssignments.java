package org.smas.fcl.cli;

import java.util.ArrayList;
import java.util.List;

import org.smas.fcl.CompiledBlock;
import org.smas.fcl.FuzzyEvaluator;

import picocli.CommandLine;

/** {@code name=value} arguments, checked against the block's inputs before anything runs. */
final class InputAssignments {
    private final int[] inputs;
    private final double[] values;

    private InputAssignments(int[] inputs, double[] values) {
        this.inputs = inputs;
        this.values = values;
    }

    static InputAssignments parse(CommandLine cmd, CompiledBlock block, List<String> args) {
        int n = block.inputs().size();
        double[] values = new double[n];
        boolean[] given = new boolean[n];
        for (String a : args) {
            int eq = a.indexOf('=');
            if (eq <= 0) {
                throw new CommandLine.ParameterException(cmd, "expected name=value, found '" + a + "'");
            }
            String name = a.substring(0, eq).trim();
            String text = a.substring(eq + 1).trim();
            int i;
            try {
                i = block.inputIndex(name);
            } catch (IllegalArgumentException e) {
                throw new CommandLine.ParameterException(cmd, e.getMessage());
            }
            try {
                values[i] = Double.parseDouble(text);
            } catch (NumberFormatException e) {
                throw new CommandLine.ParameterException(cmd, "input " + name + ": not a number: '" + text + "'");
            }
            given[i] = true;
        }
        List<String> missing = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            if (!given[i]) {
                missing.add(block.inputs().get(i).name());
            }
        }
        if (!missing.isEmpty()) {
            throw new CommandLine.ParameterException(cmd, "missing input(s): " + String.join(", ", missing)
                    + " (give name=value for each)");
        }
        int[] idx = new int[n];
        for (int i = 0; i < n; i++) {
            idx[i] = i;
        }
        return new InputAssignments(idx, values);
    }

    void applyTo(FuzzyEvaluator e) {
        for (int k = 0; k < inputs.length; k++) {
            e.setInput(inputs[k], values[k]);
        }
    }
}
