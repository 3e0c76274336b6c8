package org.smas.protocol;

/**
 * The one checked error of the decoder: what is wrong and where (piece index, column), never another
 * exception type.
 */
public final class ProtocolException extends Exception {
    private final int piece;
    private final int column;

    public ProtocolException(String what, int piece, int column) {
        super(what + " (piece " + piece + ", column " + column + ")", null, false, false);
        this.piece = piece;
        this.column = column;
    }

    /** 0-based index of the offending piece. */
    public int piece() {
        return piece;
    }

    /** 1-based column of the offending character in the message text. */
    public int column() {
        return column;
    }
}
