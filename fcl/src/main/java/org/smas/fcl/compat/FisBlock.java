package org.smas.fcl.compat;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import org.smas.fcl.CompiledBlock;
import org.smas.fcl.FuzzyEvaluator;
import org.smas.fcl.InputVariable;
import org.smas.fcl.OutputVariable;
import org.smas.fcl.RuleInfo;
import org.smas.fcl.cli.MembershipChart;

/**
 * A function block with its evaluation state, shaped like jFuzzyLogic's {@code FunctionBlock}
 * (3.x) and {@code FuzzyRuleSet} (1.x): {@link FunctionBlock} and {@link FuzzyRuleSet} are the
 * two names of it, over one evaluator.
 */
public class FisBlock {
    private final FuzzyEvaluator evaluator;
    private final Map<String, Variable> variables;
    private final Map<String, RuleBlock> ruleBlocks;

    FisBlock(FuzzyEvaluator evaluator) {
        this.evaluator = evaluator;
        this.variables = new HashMap<>();
        this.ruleBlocks = new LinkedHashMap<>();
        List<RuleInfo> rules = evaluator.block().rules();
        Map<String, List<Rule>> byBlock = new LinkedHashMap<>();
        for (int r = 0; r < rules.size(); r++) {
            byBlock.computeIfAbsent(rules.get(r).block(), k -> new ArrayList<>()).add(new Rule(evaluator, r));
        }
        byBlock.forEach((name, list) -> ruleBlocks.put(name, new RuleBlock(name, list)));
    }

    /** Another view (same evaluator, same state). */
    FisBlock(FisBlock same) {
        this.evaluator = same.evaluator;
        this.variables = same.variables;
        this.ruleBlocks = same.ruleBlocks;
    }

    public String getName() {
        return evaluator.block().name();
    }

    public CompiledBlock block() {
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

    /** An input or output by name (not case sensitive). */
    public Variable getVariable(String name) {
        Variable v = variables.get(name);
        if (v == null) {
            CompiledBlock b = evaluator.block();
            boolean output = b.outputs().stream().anyMatch(o -> o.name().equalsIgnoreCase(name));
            int index = output ? b.outputIndex(name) : b.inputIndex(name);
            v = new Variable(evaluator, output, index,
                    output ? b.outputs().get(index).name() : b.inputs().get(index).name());
            variables.put(name, v);
        }
        return v;
    }

    /** Every variable, inputs first, by name. */
    public Map<String, Variable> getVariables() {
        Map<String, Variable> all = new LinkedHashMap<>();
        for (InputVariable in : evaluator.block().inputs()) {
            all.put(in.name(), getVariable(in.name()));
        }
        for (OutputVariable out : evaluator.block().outputs()) {
            all.put(out.name(), getVariable(out.name()));
        }
        return all;
    }

    /** The rule block of that name (jFuzzyLogic 3's {@code getFuzzyRuleBlock}); null when there is none. */
    public RuleBlock getFuzzyRuleBlock(String name) {
        if (name == null) {
            return ruleBlocks.isEmpty() ? null : ruleBlocks.values().iterator().next();
        }
        for (RuleBlock rb : ruleBlocks.values()) {
            if (rb.getName().equalsIgnoreCase(name)) {
                return rb;
            }
        }
        return null;
    }

    /** All rule blocks, in file order. */
    public Map<String, RuleBlock> getRuleBlocks() {
        return java.util.Collections.unmodifiableMap(ruleBlocks);
    }

    /**
     * jFuzzyLogic opens a window per variable; here a PNG per variable is written (headless) into
     * the directory named by the system property {@code smas.fcl.chartDir}, else a new temporary
     * directory. Returns the files written.
     */
    public List<Path> chart() {
        try {
            String dir = System.getProperty("smas.fcl.chartDir");
            Path out = dir != null ? Files.createDirectories(Path.of(dir)) : Files.createTempDirectory("smas-fcl-chart");
            return chart(out);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    /** A PNG per variable ({@code BLOCK_VARIABLE.png}) into {@code dir}. */
    public List<Path> chart(Path dir) throws IOException {
        MembershipChart chart = new MembershipChart(640, 400);
        List<Path> written = new ArrayList<>();
        CompiledBlock b = evaluator.block();
        for (InputVariable v : b.inputs()) {
            Path png = dir.resolve(b.name() + "_" + v.name() + ".png");
            chart.write(b.name() + " / input " + v.name(), v.terms(), v.universeMin(), v.universeMax(), png);
            written.add(png);
        }
        for (OutputVariable v : b.outputs()) {
            Path png = dir.resolve(b.name() + "_" + v.name() + ".png");
            chart.write(b.name() + " / output " + v.name(), v.terms(), v.universeMin(), v.universeMax(), png);
            written.add(png);
        }
        return written;
    }

    @Override
    public String toString() {
        return evaluator.block().toString();
    }
}
