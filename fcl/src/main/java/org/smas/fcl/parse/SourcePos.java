package org.smas.fcl.parse;

/** A 1-based line and column in a rule file. */
public record SourcePos(int line, int column) {
    @Override
    public String toString() {
        return line + ":" + column;
    }
}
