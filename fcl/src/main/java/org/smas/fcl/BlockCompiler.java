package org.smas.fcl;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.stream.Collectors;

import org.smas.fcl.engine.RuleProgram;
import org.smas.fcl.membership.FunctionTerm;
import org.smas.fcl.membership.Membership;
import org.smas.fcl.membership.ParametricTerm;
import org.smas.fcl.membership.Singleton;
import org.smas.fcl.parse.Ast;
import org.smas.fcl.parse.SourcePos;

/** Resolves a parsed function block into a {@link CompiledBlock}; every unknown name fails here, at load. */
final class BlockCompiler {
    private final String file;
    private final Ast.BlockAst ast;
    private final List<String> warnings = new ArrayList<>();

    private BlockCompiler(String file, Ast.BlockAst ast) {
        this.file = file;
        this.ast = ast;
    }

    static CompiledBlock compile(String file, Ast.BlockAst ast) {
        return new BlockCompiler(file, ast).compile();
    }

    private CompiledBlock compile() {
        Map<String, Ast.VarDecl> decls = new LinkedHashMap<>();
        for (Ast.VarDecl d : ast.vars()) {
            Ast.VarDecl prev = decls.putIfAbsent(key(d.name()), d);
            if (prev != null) {
                throw error(d.pos(), "variable " + d.name() + " is declared twice (first at " + prev.pos() + ")");
            }
            if (!Double.isNaN(d.rangeMin())) {
                warnings.add(d.pos() + ": RANGE in the declaration of " + d.name() + " is ignored (inputs are not "
                        + "clamped; an output's range goes in its DEFUZZIFY block)");
            }
        }
        Map<String, Ast.FuzzifyAst> fuzzify = new HashMap<>();
        for (Ast.FuzzifyAst f : ast.fuzzify()) {
            Ast.VarDecl d = decls.get(key(f.variable()));
            if (d == null) {
                throw error(f.pos(), "FUZZIFY names " + f.variable() + ", which is not declared in VAR_INPUT");
            }
            if (d.output()) {
                throw error(f.pos(), f.variable() + " is an output: use DEFUZZIFY");
            }
            if (fuzzify.put(key(f.variable()), f) != null) {
                throw error(f.pos(), "second FUZZIFY block for " + f.variable());
            }
        }
        Map<String, Ast.DefuzzifyAst> defuzzify = new HashMap<>();
        for (Ast.DefuzzifyAst f : ast.defuzzify()) {
            Ast.VarDecl d = decls.get(key(f.variable()));
            if (d == null) {
                throw error(f.pos(), "DEFUZZIFY names " + f.variable() + ", which is not declared in VAR_OUTPUT");
            }
            if (!d.output()) {
                throw error(f.pos(), f.variable() + " is an input: use FUZZIFY");
            }
            if (defuzzify.put(key(f.variable()), f) != null) {
                throw error(f.pos(), "second DEFUZZIFY block for " + f.variable());
            }
        }

        List<InputVariable> inputs = new ArrayList<>();
        List<Ast.VarDecl> outputDecls = new ArrayList<>();
        for (Ast.VarDecl d : decls.values()) {
            if (d.output()) {
                outputDecls.add(d);
                continue;
            }
            Ast.FuzzifyAst f = fuzzify.get(key(d.name()));
            if (f == null) {
                warnings.add(d.pos() + ": input " + d.name() + " has no FUZZIFY block");
            }
            if (f != null) {
                for (Ast.TermAst t : f.terms()) {
                    if (t.membership() instanceof FunctionTerm) {
                        throw error(t.pos(), "term " + t.name() + " of input " + d.name() + ": a FUNCTION term is a "
                                + "Takagi–Sugeno consequent, for outputs only");
                    }
                }
            }
            inputs.add(new InputVariable(d.name(), f == null ? List.of() : terms(f.terms(), d.name()), d.rangeMin(),
                    d.rangeMax()));
        }
        // membership parameters given by variables: resolved to inputs once every input is known
        for (int i = 0; i < inputs.size(); i++) {
            InputVariable v = inputs.get(i);
            List<Term> resolved = new ArrayList<>();
            boolean changed = false;
            for (Term t : v.terms()) {
                if (t.membership() instanceof ParametricTerm pt) {
                    resolved.add(new Term(t.name(), pt.resolve(k -> inputOf(inputs, pt, k, t.name()))));
                    changed = true;
                } else {
                    resolved.add(t);
                }
            }
            if (changed) {
                inputs.set(i, new InputVariable(v.name(), resolved, v.declaredMin(), v.declaredMax()));
            }
        }
        List<OutputVariable> outputs = new ArrayList<>();
        for (Ast.VarDecl d : outputDecls) {
            Ast.DefuzzifyAst f = defuzzify.get(key(d.name()));
            if (f == null) { // jFuzzyLogic loads it: an output no rule can name, always its (absent) DEFAULT
                warnings.add(d.pos() + ": output " + d.name() + " has no DEFUZZIFY block: it has no terms and no value");
                f = new Ast.DefuzzifyAst(d.name(), d.pos(), List.of(), null, DefuzzMethod.COGS, d.pos(), null, true,
                        Double.NaN, Double.NaN);
            }
            outputs.add(output(d, f, inputs));
        }
        return rules(inputs, outputs);
    }

    private List<Term> terms(List<Ast.TermAst> asts, String variable) {
        Map<String, Ast.TermAst> seen = new HashMap<>();
        List<Term> out = new ArrayList<>();
        for (Ast.TermAst t : asts) {
            Ast.TermAst prev = seen.putIfAbsent(key(t.name()), t);
            if (prev != null) {
                throw error(t.pos(), "term " + t.name() + " of " + variable + " is defined twice (first at "
                        + prev.pos() + ")");
            }
            out.add(new Term(t.name(), t.membership()));
        }
        return out;
    }

    private OutputVariable output(Ast.VarDecl d, Ast.DefuzzifyAst f, List<InputVariable> inputs) {
        for (Ast.TermAst t : f.terms()) {
            if (t.membership() instanceof ParametricTerm pt) {
                int k = 0;
                while (pt.variable(k) == null) {
                    k++;
                }
                throw new FclException(file, pt.line(k), pt.column(k), "term " + t.name() + " of output " + d.name()
                        + ": membership parameters given by variables (" + pt.variable(k) + ") are supported in FUZZIFY "
                        + "only; an output's terms are compiled once, at load");
            }
        }
        List<Term> terms = resolveFunctions(terms(f.terms(), d.name()), inputs);
        if (terms.isEmpty()) {
            warnings.add(f.pos() + ": output " + d.name() + " has no terms: it always takes its DEFAULT");
        }
        DefuzzMethod method = f.method();
        SourcePos methodPos = f.methodPos() == null ? f.pos() : f.methodPos();
        long singletons = terms.stream().filter(t -> t.membership() instanceof Singleton).count();
        long functions = terms.stream().filter(t -> t.membership() instanceof FunctionTerm).count();
        long discrete = singletons + functions;
        if (method == null) {
            method = discrete == terms.size() ? (functions > 0 ? DefuzzMethod.COGF : DefuzzMethod.COGS) : DefuzzMethod.COG;
            warnings.add(f.pos() + ": no METHOD for " + d.name() + ": using " + method);
        }
        if (method.discrete() && discrete != terms.size()) {
            throw error(methodPos, "METHOD : " + method + " needs singleton terms only, but " + d.name()
                    + " has continuous terms");
        }
        if (!method.discrete() && discrete > 0) {
            throw error(methodPos, (functions > 0 ? "FUNCTION" : "singleton") + " terms of " + d.name()
                    + " need METHOD : COGS or COGF (found " + method + ")");
        }
        Accumulation accu = f.accumulation();
        for (Ast.RuleBlockAst rb : ast.ruleBlocks()) {
            if (rb.accumulation() == null || !writes(rb, d.name())) {
                continue;
            }
            if (accu != null && accu != rb.accumulation()) {
                throw error(rb.pos(), "ACCU : " + rb.accumulation() + " of rule block " + rb.name()
                        + " contradicts ACCU : " + accu + " for " + d.name());
            }
            accu = rb.accumulation();
        }
        if (accu == null) {
            accu = Accumulation.SUM;
            warnings.add(f.pos() + ": no ACCU for " + d.name() + ": using SUM (jFuzzyLogic's default); "
                    + "write ACCU : MAX; for the usual Mamdani system");
        }
        boolean rangeGiven = !Double.isNaN(f.rangeMin());
        double lo = rangeGiven ? f.rangeMin() : terms.stream().mapToDouble(t -> t.membership().universeMin())
                .filter(v -> !Double.isNaN(v)).min().orElse(0);
        double hi = rangeGiven ? f.rangeMax() : terms.stream().mapToDouble(t -> t.membership().universeMax())
                .filter(v -> !Double.isNaN(v)).max().orElse(0);
        if (!method.discrete() && !terms.isEmpty() && !(lo < hi)) {
            // jFuzzyLogic loads it and samples every point at lo: the output is lo whenever a rule fires
            warnings.add(f.pos() + ": output " + d.name() + " has an empty universe [" + Membership.num(lo) + ", "
                    + Membership.num(hi) + "]: it is " + Membership.num(lo) + " whenever a rule fires; give RANGE "
                    + ":= (lo .. hi); for a real output");
        }
        boolean keepLast = f.defaultNc() || f.defaultValue() == null;
        double def = f.defaultValue() == null ? Double.NaN : f.defaultValue();
        return new OutputVariable(d.name(), terms, accu, method, def, keepLast, lo, hi, rangeGiven);
    }

    private int inputOf(List<InputVariable> inputs, ParametricTerm pt, int k, String term) {
        for (int i = 0; i < inputs.size(); i++) {
            if (inputs.get(i).name().equalsIgnoreCase(pt.variable(k))) {
                return i;
            }
        }
        throw new FclException(file, pt.line(k), pt.column(k), "unknown input variable '" + pt.variable(k)
                + "' as a parameter of term " + term + " (inputs: "
                + inputs.stream().map(InputVariable::name).collect(Collectors.joining(", ")) + ")");
    }

    /** FUNCTION terms with their variables resolved to input indices (an unknown name fails here). */
    private List<Term> resolveFunctions(List<Term> terms, List<InputVariable> inputs) {
        List<Term> out = new ArrayList<>();
        for (Term t : terms) {
            if (t.membership() instanceof FunctionTerm ft) {
                out.add(new Term(t.name(), ft.resolve(v -> {
                    for (int i = 0; i < inputs.size(); i++) {
                        if (inputs.get(i).name().equalsIgnoreCase(v.name())) {
                            return i;
                        }
                    }
                    throw new FclException(file, v.line(), v.column(), "unknown input variable '" + v.name()
                            + "' in FUNCTION term " + t.name() + " (inputs: "
                            + inputs.stream().map(InputVariable::name).collect(Collectors.joining(", ")) + ")");
                })));
            } else {
                out.add(t);
            }
        }
        return out;
    }

    private static boolean writes(Ast.RuleBlockAst rb, String output) {
        return rb.rules().stream().flatMap(r -> r.consequents().stream())
                .anyMatch(c -> c.variable().equalsIgnoreCase(output));
    }

    private CompiledBlock rules(List<InputVariable> inputs, List<OutputVariable> outputs) {
        Map<Long, Integer> slotOf = new LinkedHashMap<>();
        List<Membership> slotMf = new ArrayList<>();
        List<Integer> slotIn = new ArrayList<>();
        List<Integer> code = new ArrayList<>();
        List<Integer> start = new ArrayList<>();
        List<Connectives> conn = new ArrayList<>();
        List<Double> weights = new ArrayList<>();
        List<int[]> cons = new ArrayList<>();
        List<Boolean> consProd = new ArrayList<>();
        List<RuleInfo> infos = new ArrayList<>();
        int maxStack = 1;
        Map<String, Ast.RuleBlockAst> blockNames = new HashMap<>();
        for (Ast.RuleBlockAst rb : ast.ruleBlocks()) {
            Ast.RuleBlockAst prev = blockNames.putIfAbsent(key(rb.name()), rb);
            if (prev != null) {
                throw error(rb.pos(), "rule block " + rb.name() + " is defined twice (first at " + prev.pos() + ")");
            }
            Connectives c = rb.connectives() == null ? Connectives.MIN_MAX : rb.connectives();
            if (rb.connectivesConflict()) {
                warnings.add(rb.pos() + ": rule block " + rb.name() + " has AND/OR lines of different pairs; the last "
                        + "one applies to both: AND " + c.andName() + ", OR " + c.orName());
            }
            if (rb.name().isEmpty()) {
                warnings.add(rb.pos() + ": a rule block without a name");
            }
            boolean prod = rb.activation() == Activation.PROD;
            if (rb.rules().isEmpty()) {
                warnings.add(rb.pos() + ": rule block " + rb.name() + " has no rules");
            }
            for (Ast.RuleAst r : rb.rules()) {
                int ruleIndex = weights.size();
                start.add(code.size());
                int depth = emit(r.condition(), inputs, slotOf, slotMf, slotIn, code);
                maxStack = Math.max(maxStack, depth);
                conn.add(c);
                weights.add(r.weight());
                if (r.mixedAndOr()) {
                    warnings.add(r.pos() + ": rule " + r.label() + " mixes AND and OR without parentheses; they "
                            + "are read left to right with equal precedence");
                }
                for (Ast.Consequent k : r.consequents()) {
                    int o = -1;
                    for (int i = 0; i < outputs.size(); i++) {
                        if (outputs.get(i).name().equalsIgnoreCase(k.variable())) {
                            o = i;
                        }
                    }
                    if (o < 0) {
                        boolean isInput = inputs.stream().anyMatch(v -> v.name().equalsIgnoreCase(k.variable()));
                        throw error(k.variablePos(), isInput
                                ? k.variable() + " is an input; a consequent must name an output"
                                : "unknown output variable '" + k.variable() + "' (outputs: "
                                        + outputs.stream().map(OutputVariable::name).collect(Collectors.joining(", ")) + ")");
                    }
                    OutputVariable ov = outputs.get(o);
                    int t = ov.termIndex(k.term());
                    if (t < 0) {
                        throw error(k.termPos(), unknownTerm(k.term(), ov.name(), ov.terms()));
                    }
                    cons.add(new int[] {ruleIndex, o, t});
                    consProd.add(prod);
                }
                infos.add(new RuleInfo(rb.name(), r.label(), r.text(), r.weight(), r.pos().line(), c,
                        prod ? Activation.PROD : Activation.MIN));
            }
        }
        start.add(code.size());
        if (infos.isEmpty()) {
            warnings.add(ast.pos() + ": function block " + ast.name() + " has no rules");
        }
        int[] cr = new int[cons.size()];
        int[] co = new int[cons.size()];
        int[] ct = new int[cons.size()];
        boolean[] cp = new boolean[cons.size()];
        for (int i = 0; i < cr.length; i++) {
            cr[i] = cons.get(i)[0];
            co[i] = cons.get(i)[1];
            ct[i] = cons.get(i)[2];
            cp[i] = consProd.get(i);
        }
        RuleProgram program = new RuleProgram(slotMf.toArray(new Membership[0]),
                slotIn.stream().mapToInt(Integer::intValue).toArray(),
                code.stream().mapToInt(Integer::intValue).toArray(),
                start.stream().mapToInt(Integer::intValue).toArray(), conn.toArray(new Connectives[0]),
                weights.stream().mapToDouble(Double::doubleValue).toArray(), maxStack, cr, co, ct, cp);
        return new CompiledBlock(ast.name(), file, inputs, outputs, infos, warnings, program);
    }

    /** Emits postfix code; returns the stack depth it needs. */
    private int emit(Ast.Condition c, List<InputVariable> inputs, Map<Long, Integer> slotOf, List<Membership> slotMf,
            List<Integer> slotIn, List<Integer> code) {
        if (c instanceof Ast.Is is) {
            int in = -1;
            for (int i = 0; i < inputs.size(); i++) {
                if (inputs.get(i).name().equalsIgnoreCase(is.variable())) {
                    in = i;
                }
            }
            if (in < 0) {
                boolean isOutput = ast.vars().stream().anyMatch(v -> v.output() && v.name().equalsIgnoreCase(is.variable()));
                throw error(is.variablePos(), isOutput
                        ? is.variable() + " is an output; a condition must name an input"
                        : "unknown input variable '" + is.variable() + "' (inputs: "
                                + inputs.stream().map(InputVariable::name).collect(Collectors.joining(", ")) + ")");
            }
            InputVariable v = inputs.get(in);
            int t = v.termIndex(is.term());
            if (t < 0) {
                throw error(is.termPos(), unknownTerm(is.term(), v.name(), v.terms()));
            }
            long k = ((long) in << 32) | t;
            Integer slot = slotOf.get(k);
            if (slot == null) {
                slot = slotMf.size();
                slotOf.put(k, slot);
                slotMf.add(v.terms().get(t).membership());
                slotIn.add(in);
            }
            code.add(slot);
            if (is.negated()) {
                code.add(RuleProgram.NOT);
            }
            return 1;
        }
        if (c instanceof Ast.Not n) {
            int d = emit(n.inner(), inputs, slotOf, slotMf, slotIn, code);
            code.add(RuleProgram.NOT);
            return d;
        }
        Ast.Condition l;
        Ast.Condition r;
        int op;
        if (c instanceof Ast.And a) {
            l = a.left();
            r = a.right();
            op = RuleProgram.AND;
        } else {
            Ast.Or o = (Ast.Or) c;
            l = o.left();
            r = o.right();
            op = RuleProgram.OR;
        }
        int dl = emit(l, inputs, slotOf, slotMf, slotIn, code);
        int dr = emit(r, inputs, slotOf, slotMf, slotIn, code);
        code.add(op);
        return Math.max(dl, dr + 1);
    }

    private static String unknownTerm(String term, String variable, List<Term> terms) {
        return "unknown term '" + term + "' of " + variable + " (terms: "
                + terms.stream().map(Term::name).collect(Collectors.joining(", ")) + ")";
    }

    private static String key(String name) {
        return name.toLowerCase(Locale.ROOT);
    }

    private FclException error(SourcePos pos, String problem) {
        return new FclException(file, pos.line(), pos.column(), problem);
    }
}
