package org.smas.fcl.cli;

import java.io.PrintWriter;
import java.util.List;
import java.util.concurrent.Callable;

import org.smas.fcl.CompiledBlock;
import org.smas.fcl.FuzzyEvaluator;
import org.smas.fcl.InputVariable;
import org.smas.fcl.RuleInfo;
import org.smas.fcl.Term;

import picocli.CommandLine;
import picocli.CommandLine.Command;

/** Prints every term's membership, every rule's degree of support and the outputs. */
@Command(name = "explain", mixinStandardHelpOptions = true,
        description = "Evaluate once and print each input term's membership, each rule's degree of support and "
                + "the outputs.")
final class ExplainCommand implements Callable<Integer> {
    @CommandLine.Spec
    CommandLine.Model.CommandSpec spec;

    @CommandLine.Mixin
    BlockInputs in;

    @Override
    public Integer call() {
        CommandLine cmd = spec.commandLine();
        CompiledBlock fb = in.loadOrReport(cmd);
        if (fb == null) {
            return 1;
        }
        InputAssignments inputs = InputAssignments.parse(cmd, fb, in.assignments);
        FuzzyEvaluator e = fb.newEvaluator(in.mode);
        inputs.applyTo(e);
        e.evaluate();
        PrintWriter out = cmd.getOut();
        out.println("FUNCTION_BLOCK " + fb.name());
        for (int i = 0; i < fb.inputs().size(); i++) {
            InputVariable v = fb.inputs().get(i);
            StringBuilder sb = new StringBuilder("  " + v.name() + " = " + e.input(i) + ":");
            for (int t = 0; t < v.terms().size(); t++) {
                sb.append(' ').append(v.terms().get(t).name()).append('=').append(e.termDegree(i, t));
            }
            out.println(sb);
        }
        List<RuleInfo> rules = fb.rules();
        for (int r = 0; r < rules.size(); r++) {
            RuleInfo info = rules.get(r);
            double d = e.ruleDegree(r);
            out.println((d > 0 ? "* " : "  ") + info.block() + " RULE " + info.label() + " : " + d + "   " + info.text());
        }
        for (int o = 0; o < fb.outputs().size(); o++) {
            out.println(fb.outputs().get(o).name() + "=" + e.output(o));
        }
        out.flush();
        return 0;
    }
}
