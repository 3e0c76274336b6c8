package org.smas.fcl.cli;

import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.concurrent.Callable;

import org.smas.fcl.FclException;
import org.smas.fcl.CompiledBlock;
import org.smas.fcl.FuzzySystem;
import org.smas.fcl.InputVariable;
import org.smas.fcl.OutputVariable;
import org.smas.fcl.RuleInfo;
import org.smas.fcl.Term;
import org.smas.fcl.membership.Membership;

import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Parameters;

/** Parses a file and prints its variables, terms, rules and problems. */
@Command(name = "check", mixinStandardHelpOptions = true,
        description = "Parse FILE and print its variables, terms, rules and problems (exit 1 on an error).")
final class CheckCommand implements Callable<Integer> {
    @CommandLine.Spec
    CommandLine.Model.CommandSpec spec;

    @Parameters(index = "0", paramLabel = "FILE", description = "the FCL file")
    Path file;

    @Override
    public Integer call() {
        PrintWriter out = spec.commandLine().getOut();
        FuzzySystem system;
        try {
            system = LoadedBlock.system(spec.commandLine(), file);
        } catch (FclException e) {
            spec.commandLine().getErr().println("error: " + e.getMessage());
            spec.commandLine().getErr().flush();
            out.println("problems: 1 error");
            out.flush();
            return 1;
        }
        int warnings = 0;
        for (CompiledBlock b : system.blocks()) {
            out.println("FUNCTION_BLOCK " + b.name());
            for (InputVariable v : b.inputs()) {
                out.println("  input " + v.name());
                terms(out, v.terms());
            }
            for (OutputVariable v : b.outputs()) {
                out.println("  output " + v.name() + "  universe [" + Membership.num(v.universeMin()) + ", "
                        + Membership.num(v.universeMax()) + "]  METHOD " + v.method() + "  ACCU " + v.accumulation()
                        + "  DEFAULT " + (v.keepLast() ? "NC" : Membership.num(v.defaultValue())));
                terms(out, v.terms());
            }
            out.println("  rules (" + b.rules().size() + ")");
            String lastBlock = null;
            for (RuleInfo r : b.rules()) {
                if (!r.block().equals(lastBlock)) {
                    out.println("   RULEBLOCK " + r.block() + ": AND " + r.connectives().andName() + ", OR "
                            + r.connectives().orName() + ", ACT " + r.activation());
                    lastBlock = r.block();
                }
                out.println("    " + r.block() + " RULE " + r.label() + ": " + r.text());
            }
            for (String w : b.warnings()) {
                out.println("  warning: " + system.fileName() + ":" + w);
                warnings++;
            }
        }
        out.println("problems: " + (warnings == 0 ? "none" : warnings + " warning(s)"));
        out.flush();
        return 0;
    }

    private static void terms(PrintWriter out, java.util.List<Term> terms) {
        for (Term t : terms) {
            out.println("    " + t.name() + " := " + t.membership().toFcl());
        }
    }
}
