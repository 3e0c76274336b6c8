package org.smas.protocol;

/**
 * The one checked error of the decoder: what is wrong and where (piece index, column), never another
 * exception type. The {@link Kind} lets transports count drops by cause.
 */
public final class ProtocolException extends Exception {
    /** Why a message was refused. */
    public enum Kind {
        /** Syntax or value error: bad prefix, missing field, bad number, id or code out of range. */
        MALFORMED,
        /** Longer than the codec's or the transport's limit. */
        OVERSIZED,
        /** A byte or character that is not printable ASCII (or tab, CR, LF). */
        NON_ASCII,
        /** A {@code CH} code that is not 1, 2 or 7. */
        UNKNOWN_CHANNEL
    }

    private final Kind kind;
    private final int piece;
    private final int column;

    public ProtocolException(String what, int piece, int column) {
        this(Kind.MALFORMED, what, piece, column);
    }

    public ProtocolException(Kind kind, String what, int piece, int column) {
        super(what + " (piece " + piece + ", column " + column + ")", null, false, false);
        this.kind = kind;
        this.piece = piece;
        this.column = column;
    }

    public Kind kind() {
        return kind;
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
