package org.smas.protocol;

/**
 * Text codec of every {@link Message} (docs/PROTOCOL.md). Thread-safe; counts the unknown pieces it skipped.
 * TODO(netcommon): full implementation.
 */
public final class ProtocolCodec {

    /** Decodes one message (one datagram's or one line's text). */
    public Message decode(CharSequence text) throws ProtocolException {
        throw new ProtocolException("codec not implemented", 0, 1);
    }

    /** Canonical text of a message, ending with {@code ;}, no line terminator. */
    public String encode(Message m) {
        StringBuilder sb = new StringBuilder(256);
        encodeTo(m, sb);
        return sb.toString();
    }

    /** Appends the canonical text of a message to {@code out}. */
    public void encodeTo(Message m, StringBuilder out) {
        throw new UnsupportedOperationException("codec not implemented");
    }

    /** Unknown pieces skipped so far (a newer peer may add pieces). */
    public long unknownPieces() {
        return 0;
    }
}
