package org.smas.protocol;

import java.util.concurrent.atomic.LongAdder;
import org.smas.protocol.ProtocolException.Kind;

/**
 * Text codec of every {@link Message} (docs/PROTOCOL.md). Thread-safe; counts the unknown pieces it skipped.
 * Decoding accepts what peers write (extra white space, a missing final {@code ;}, exponents, long
 * doubles); encoding writes the canonical form, which decodes back to an equal message with every double
 * bit for bit the same. Neither direction uses regular expressions or splitting; each thread reuses one
 * scratch buffer per direction.
 */
public final class ProtocolCodec {
    /** Longest message text accepted by default; an 11-object frame is about 800 characters. */
    public static final int DEFAULT_MAX_LENGTH = 4096;

    /** Per-thread copy of the text being decoded: scanning an array is much faster than charAt. */
    private static final ThreadLocal<char[]> SCRATCH = ThreadLocal.withInitial(() -> new char[1024]);

    private final int maxLength;
    private final LongAdder unknownPieces = new LongAdder();

    public ProtocolCodec() {
        this(DEFAULT_MAX_LENGTH);
    }

    /** A codec that refuses texts longer than {@code maxLength} characters. */
    public ProtocolCodec(int maxLength) {
        if (maxLength < 16) {
            throw new IllegalArgumentException("max length too small: " + maxLength);
        }
        this.maxLength = maxLength;
    }

    public int maxLength() {
        return maxLength;
    }

    /** Decodes one message (one datagram's or one line's text). */
    public Message decode(CharSequence text) throws ProtocolException {
        if (text == null) {
            throw new ProtocolException("no text", 0, 1);
        }
        int n = text.length();
        checkLength(n);
        char[] chars = scratch(n);
        if (text instanceof String s) {
            s.getChars(0, n, chars, 0);
        } else {
            for (int i = 0; i < n; i++) {
                chars[i] = text.charAt(i);
            }
        }
        return decode(chars, n);
    }

    /**
     * Decodes one message from bytes as received (a datagram, a line without its terminator); a byte above
     * 0x7F is refused as {@link Kind#NON_ASCII}.
     */
    public Message decode(byte[] bytes, int offset, int length) throws ProtocolException {
        checkLength(length);
        char[] chars = scratch(length);
        for (int i = 0; i < length; i++) {
            byte b = bytes[offset + i];
            if (b < 0) {
                throw new ProtocolException(Kind.NON_ASCII, String.format("byte 0x%02X is not ASCII", b & 0xFF),
                        pieceAt(bytes, offset, i), i + 1);
            }
            chars[i] = (char) b;
        }
        return decode(chars, length);
    }

    private Message decode(char[] chars, int n) throws ProtocolException {
        MessageReader reader = new MessageReader(chars, n);
        try {
            return reader.read();
        } finally {
            if (reader.skipped() > 0) {
                unknownPieces.add(reader.skipped());
            }
        }
    }

    private void checkLength(int n) throws ProtocolException {
        if (n > maxLength) {
            throw new ProtocolException(Kind.OVERSIZED,
                    "message of " + n + " characters exceeds the limit of " + maxLength, 0, maxLength + 1);
        }
    }

    private static char[] scratch(int n) {
        char[] chars = SCRATCH.get();
        if (chars.length < n) {
            chars = new char[Math.max(n, chars.length * 2)];
            SCRATCH.set(chars);
        }
        return chars;
    }

    private static int pieceAt(byte[] bytes, int offset, int index) {
        int piece = 0;
        for (int i = 0; i < index; i++) {
            if (bytes[offset + i] == ';') {
                piece++;
            }
        }
        return piece;
    }

    /**
     * Canonical text of a message, ending with {@code ;}, no line terminator.
     *
     * @throws IllegalArgumentException when the message holds a value the protocol cannot carry (non-finite
     *                                  number, id or code out of range, a name with white space, …)
     */
    public String encode(Message m) {
        return MessageWriter.write(m).toString();
    }

    /** Appends the canonical text of a message to {@code out} (nothing when it throws, as {@link #encode}). */
    public void encodeTo(Message m, StringBuilder out) {
        MessageWriter.write(m).copyTo(out);
    }

    /** Hands the canonical text of a message, as ASCII bytes, to {@code out} (e.g. {@code byteBuf::writeBytes}). */
    public void encodeTo(Message m, AsciiSink out) {
        MessageWriter.write(m).copyTo(out);
    }

    /** The canonical text of a message as ASCII bytes (a fresh array, for sending the same bytes many times). */
    public byte[] encodeBytes(Message m) {
        return MessageWriter.write(m).toBytes();
    }

    /** Unknown pieces skipped so far (a newer peer may add pieces). */
    public long unknownPieces() {
        return unknownPieces.sum();
    }
}
