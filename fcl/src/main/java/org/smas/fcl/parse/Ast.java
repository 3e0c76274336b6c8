package org.smas.fcl.parse;

import java.util.List;

import org.smas.fcl.Accumulation;
import org.smas.fcl.Activation;
import org.smas.fcl.Connectives;
import org.smas.fcl.DefuzzMethod;
import org.smas.fcl.membership.Membership;

/** The syntax tree of an FCL file, as written (names unresolved). */
public final class Ast {
    private Ast() {
    }

    public record FileAst(String fileName, List<BlockAst> blocks) {
    }

    public record BlockAst(String name, SourcePos pos, List<VarDecl> vars, List<FuzzifyAst> fuzzify,
            List<DefuzzifyAst> defuzzify, List<RuleBlockAst> ruleBlocks) {
    }

    public record VarDecl(String name, SourcePos pos, boolean output, double rangeMin, double rangeMax) {
    }

    public record TermAst(String name, SourcePos pos, Membership membership) {
    }

    public record FuzzifyAst(String variable, SourcePos pos, List<TermAst> terms) {
    }

    /** Null fields were not written. */
    public record DefuzzifyAst(String variable, SourcePos pos, List<TermAst> terms, Accumulation accumulation,
            DefuzzMethod method, SourcePos methodPos, Double defaultValue, boolean defaultNc, double rangeMin,
            double rangeMax) {
    }

    /** {@code connectivesLines} counts AND/OR lines (the last wins); nulls were not written. */
    public record RuleBlockAst(String name, SourcePos pos, Connectives connectives, int connectivesLines,
            boolean connectivesConflict, Activation activation, Accumulation accumulation, List<RuleAst> rules) {
    }

    public record RuleAst(String label, SourcePos pos, Condition condition, List<Consequent> consequents,
            double weight, boolean mixedAndOr, String text) {
    }

    public record Consequent(String variable, SourcePos variablePos, String term, SourcePos termPos) {
    }

    public sealed interface Condition permits Is, Not, And, Or {
    }

    public record Is(String variable, SourcePos variablePos, String term, SourcePos termPos, boolean negated)
            implements Condition {
    }

    public record Not(Condition inner) implements Condition {
    }

    public record And(Condition left, Condition right) implements Condition {
    }

    public record Or(Condition left, Condition right) implements Condition {
    }
}
