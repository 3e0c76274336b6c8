package org.smas.fcl;

/**
 * A rule file that cannot be loaded: a syntax error, a rule naming an unknown variable or term,
 * an inconsistent definition or an unreadable file. The message reads
 * {@code file:line:column: what was expected}.
 */
public final class FclException extends RuntimeException {
    private static final long serialVersionUID = 1L;

    private final String file;
    private final int line;
    private final int column;
    private final String problem;

    public FclException(String file, int line, int column, String problem) {
        super(file + ":" + line + ":" + column + ": " + problem);
        this.file = file;
        this.line = line;
        this.column = column;
        this.problem = problem;
    }

    public FclException(String file, String problem, Throwable cause) {
        super(file + ": " + problem, cause);
        this.file = file;
        this.line = 0;
        this.column = 0;
        this.problem = problem;
    }

    public String file() {
        return file;
    }

    /** 1-based line, 0 when the problem has no position (an unreadable file). */
    public int line() {
        return line;
    }

    /** 1-based column, 0 when the problem has no position. */
    public int column() {
        return column;
    }

    /** The message without the position prefix. */
    public String problem() {
        return problem;
    }
}
