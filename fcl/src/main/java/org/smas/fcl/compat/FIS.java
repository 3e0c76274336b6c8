package org.smas.fcl.compat;

import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Map;

import org.smas.fcl.CogMode;
import org.smas.fcl.CompiledBlock;
import org.smas.fcl.FuzzySystem;

/**
 * A facade shaped like jFuzzyLogic's {@code FIS}, for code written against it:
 * <pre>
 * FIS fis = FIS.load("fcl/ballPassing.fcl");
 * fis.setVariable("distance", 4.0);
 * fis.setVariable("angle", 30.0);
 * fis.evaluate();
 * double turn = fis.getVariable("turn").getValue();
 * </pre>
 * Both generations of jFuzzyLogic's calls work: 3.x {@code getFunctionBlock(name)},
 * {@code getVariable(v).getMembership(term)}, {@code getFuzzyRuleBlock(rb).getRules()} with each
 * rule's {@code getDegreeOfSupport()}; 1.x {@code getFuzzyRuleSet()}, {@code frs.setVariable},
 * {@code frs.evaluate()}, {@code frs.getVariable(v).getLatestDefuzzifiedValue()}, {@code frs.chart()}.
 * A FIS holds evaluation state: use one per thread. As in jFuzzyLogic, {@link #load(String)},
 * {@link #load(String, boolean)} and {@link #createFromString} return null for a missing or bad file
 * (the reason, file:line:column, goes to standard error), so a caller's {@code if (fis == null)}
 * check works; {@link #load(String, CogMode)} and {@link #load(Path, CogMode)} throw an
 * {@link org.smas.fcl.FclException} instead. The shared, immutable model is {@link #system()}.
 */
public final class FIS {
    private final FuzzySystem system;
    private final CogMode mode;
    private final Map<String, FunctionBlock> blocks = new LinkedHashMap<>();

    private FIS(FuzzySystem system, CogMode mode) {
        this.system = system;
        this.mode = mode;
    }

    /** Wraps an already loaded system (share the system, not the FIS, between threads). */
    public static FIS of(FuzzySystem system, CogMode mode) {
        return new FIS(system, mode);
    }

    /**
     * Loads a file; when there is no such file, the classpath resource of that name. Exact COG. Null when it
     * cannot be loaded (jFuzzyLogic's contract); the reason goes to standard error.
     */
    public static FIS load(String fileName) {
        return orNull(() -> load(fileName, CogMode.EXACT));
    }

    /** jFuzzyLogic's signature: null when the file cannot be loaded; {@code verbose} is ignored. */
    public static FIS load(String fileName, boolean verbose) {
        return load(fileName);
    }

    private static FIS orNull(java.util.function.Supplier<FIS> load) {
        try {
            return load.get();
        } catch (org.smas.fcl.FclException | java.io.UncheckedIOException e) {
            System.err.println(e.getMessage());
            return null;
        }
    }

    public static FIS load(String fileName, CogMode mode) {
        Path p = Path.of(fileName);
        FuzzySystem s = java.nio.file.Files.exists(p) ? FuzzySystem.load(p) : FuzzySystem.fromResource(fileName);
        return new FIS(s, mode);
    }

    public static FIS load(Path path, CogMode mode) {
        return new FIS(FuzzySystem.load(path), mode);
    }

    /** Parses FCL text, as jFuzzyLogic's {@code createFromString}: null when it does not parse. */
    public static FIS createFromString(String fcl, boolean verbose) {
        return orNull(() -> new FIS(FuzzySystem.parse(fcl, "<string>"), CogMode.EXACT));
    }

    public FuzzySystem system() {
        return system;
    }

    /** The named block; null or an empty name gives the first block (as in jFuzzyLogic). */
    public FunctionBlock getFunctionBlock(String name) {
        CompiledBlock b = name == null || name.isEmpty() ? system.firstBlock() : system.block(name);
        return blocks.computeIfAbsent(b.name(), k -> new FunctionBlock(b.newEvaluator(mode)));
    }

    /** jFuzzyLogic 1.x: the rule set of the first block (the same state as {@code getFunctionBlock(null)}). */
    public FuzzyRuleSet getFuzzyRuleSet() {
        return getFuzzyRuleSet(null);
    }

    /** jFuzzyLogic 1.x: the rule set of the named block. */
    public FuzzyRuleSet getFuzzyRuleSet(String name) {
        return new FuzzyRuleSet(getFunctionBlock(name));
    }

    /** Charts every block (see {@link FisBlock#chart()}). */
    public java.util.List<Path> chart() {
        java.util.List<Path> all = new java.util.ArrayList<>();
        for (CompiledBlock b : system.blocks()) {
            all.addAll(getFunctionBlock(b.name()).chart());
        }
        return all;
    }

    /** Sets an input of the first block. */
    public void setVariable(String name, double value) {
        getFunctionBlock(null).setVariable(name, value);
    }

    /** Evaluates the first block. */
    public void evaluate() {
        getFunctionBlock(null).evaluate();
    }

    /** A variable of the first block. */
    public Variable getVariable(String name) {
        return getFunctionBlock(null).getVariable(name);
    }

    @Override
    public String toString() {
        return "FIS " + system.fileName() + " " + system.blocks();
    }
}
