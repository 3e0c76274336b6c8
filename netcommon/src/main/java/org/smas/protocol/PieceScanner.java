package org.smas.protocol;

import org.smas.protocol.ProtocolException.Kind;

/**
 * Walks one message's text piece by piece and field by field, reading numbers in place (no regex, no
 * split, no substrings on the fast path). Every character passes through exactly one check, so non-ASCII
 * and control characters are caught wherever they are. Errors carry the piece index and 1-based column.
 * One instance per decode; not thread-safe.
 */
final class PieceScanner {
    private final char[] text;
    private final int length;
    private int pos;
    private int piece = -1;
    private int fieldStart;
    private String pieceWord = "";

    /** Scans {@code text[0, length)}. */
    PieceScanner(char[] text, int length) {
        this.text = text;
        this.length = length;
    }

    /** Index of the current piece (0 = the CH piece). */
    int piece() {
        return piece;
    }

    /**
     * Moves to the next piece and reads its prefix. Returns {@code false} at the end of the text (only
     * white space may follow the last {@code ;}).
     */
    boolean nextPiece() throws ProtocolException {
        skipSpace();
        if (pos >= length) {
            return false;
        }
        piece++;
        fieldStart = pos;
        if (text[pos] == ';') {
            throw error("empty piece");
        }
        return true;
    }

    /** Reads the prefix word of the current piece: the known {@link Piece}, or {@code null} for an unknown word. */
    Piece prefix() throws ProtocolException {
        int start = pos;
        fieldStart = start;
        char c = text[pos];
        if (c < 'A' || c > 'Z') {
            throw badChar(c, "prefix must start with a capital letter");
        }
        pos++;
        while (pos < length) {
            c = text[pos];
            if ((c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9')) {
                pos++;
            } else if (isDelimiter(c)) {
                break;
            } else {
                throw badChar(c, "prefix may hold only capital letters and digits");
            }
        }
        Piece p = Piece.lookup(text, start, pos);
        pieceWord = p != null ? p.word() : new String(text, start, pos - start);
        return p;
    }

    /** Ends the current piece: only white space may remain before its {@code ;} (or the end of the text). */
    void endPiece() throws ProtocolException {
        skipSpace();
        if (pos >= length) {
            return;
        }
        char c = text[pos];
        if (c == ';') {
            pos++;
            return;
        }
        fieldStart = pos;
        throw error("unexpected extra field in piece " + pieceWord);
    }

    /** Skips the rest of the current piece (an unknown or unused piece), still checking its characters. */
    void skipPiece() throws ProtocolException {
        while (pos < length) {
            char c = text[pos];
            if (c == ';') {
                pos++;
                return;
            }
            if (c > '~' || (c < ' ' && !isSpace(c))) {
                fieldStart = pos;
                throw badChar(c, "");
            }
            pos++;
        }
    }

    /** Number of fields left in the current piece, without consuming them. */
    int remainingFields() {
        int count = 0;
        boolean inField = false;
        for (int i = pos; i < length; i++) {
            char c = text[i];
            if (c == ';') {
                break;
            }
            boolean space = isSpace(c);
            if (!space && !inField) {
                count++;
            }
            inField = !space;
        }
        return count;
    }

    long readLong(String what, long min, long max) throws ProtocolException {
        startField(what);
        int i = pos;
        boolean negative = false;
        char c = text[i];
        if (c == '-') {
            negative = true;
            i++;
        }
        int digitsStart = i;
        long value = 0;
        while (i < length && (c = text[i]) >= '0' && c <= '9') {
            int d = c - '0';
            if (value > (Long.MAX_VALUE - d) / 10) {
                throw error(what + " out of range " + min + ".." + max);
            }
            value = value * 10 + d;
            i++;
        }
        if (i == digitsStart) {
            throw notNumber(what, i, "an integer");
        }
        endNumber(what, i, "an integer");
        value = negative ? -value : value;
        if (value < min || value > max) {
            throw error(what + " " + value + " out of range " + min + ".." + max);
        }
        return value;
    }

    int readInt(String what, int min, int max) throws ProtocolException {
        return (int) readLong(what, min, max);
    }

    /** A finite decimal number: {@code [-+]digits[.digits][(e|E)[-+]digits]}, also {@code .5} and {@code 5.}. */
    double readDouble(String what) throws ProtocolException {
        startField(what);
        int start = pos;
        int i = pos;
        char c = text[i];
        boolean negative = c == '-';
        if (negative || c == '+') {
            i++;
        }
        long mantissa = 0;
        int significant = 0;
        int exp10 = 0;
        boolean truncated = false;
        boolean anyDigit = false;
        while (i < length && (c = text[i]) >= '0' && c <= '9') {
            anyDigit = true;
            if (significant < 19) {
                if (mantissa != 0 || c != '0') {
                    mantissa = mantissa * 10 + (c - '0');
                    significant++;
                }
            } else {
                exp10++;
                truncated |= c != '0';
            }
            i++;
        }
        if (i < length && text[i] == '.') {
            i++;
            while (i < length && (c = text[i]) >= '0' && c <= '9') {
                anyDigit = true;
                if (significant < 19) {
                    if (mantissa != 0 || c != '0') {
                        mantissa = mantissa * 10 + (c - '0');
                        significant++;
                    }
                    exp10--;
                } else {
                    truncated |= c != '0';
                }
                i++;
            }
        }
        if (!anyDigit) {
            throw notNumber(what, i, "a number");
        }
        if (i < length && ((c = text[i]) == 'e' || c == 'E')) {
            i++;
            boolean expNegative = false;
            if (i < length && ((c = text[i]) == '-' || c == '+')) {
                expNegative = c == '-';
                i++;
            }
            int expStart = i;
            int e = 0;
            while (i < length && (c = text[i]) >= '0' && c <= '9') {
                if (e < 100_000) {
                    e = e * 10 + (c - '0');
                }
                i++;
            }
            if (i == expStart) {
                throw notNumber(what, i, "a number");
            }
            exp10 += expNegative ? -e : e;
        }
        endNumber(what, i, "a number");
        double v = truncated ? DecimalToDouble.UNDECIDED : DecimalToDouble.toDouble(mantissa, exp10);
        if (Double.isNaN(v)) {
            v = Math.abs(Double.parseDouble(new String(text, start, i - start)));
        }
        if (Double.isInfinite(v)) {
            fieldStart = start;
            throw error(what + " is not a finite number");
        }
        return negative ? -v : v;
    }

    /** A token of printable ASCII other than {@code ;}. */
    String readToken(String what) throws ProtocolException {
        startField(what);
        int start = pos;
        while (pos < length) {
            char c = text[pos];
            if (isDelimiter(c)) {
                break;
            }
            if (c > '~' || c < ' ') {
                fieldStart = pos;
                throw badChar(c, "");
            }
            pos++;
        }
        return new String(text, start, pos - start);
    }

    /** The rest of the piece with surrounding white space removed ("" when none), for free text. */
    String readRest() throws ProtocolException {
        skipSpace();
        int start = pos;
        int end = pos;
        while (pos < length) {
            char c = text[pos];
            if (c == ';') {
                break;
            }
            if (c > '~' || (c < ' ' && !isSpace(c))) {
                fieldStart = pos;
                throw badChar(c, "");
            }
            pos++;
            if (!isSpace(c)) {
                end = pos;
            }
        }
        return new String(text, start, end - start);
    }

    /** An error at the start of the current field. */
    ProtocolException error(String what) {
        return new ProtocolException(Kind.MALFORMED, what, Math.max(piece, 0), fieldStart + 1);
    }

    ProtocolException error(Kind kind, String what) {
        return new ProtocolException(kind, what, Math.max(piece, 0), fieldStart + 1);
    }

    private void startField(String what) throws ProtocolException {
        skipSpace();
        fieldStart = pos;
        if (pos >= length || text[pos] == ';') {
            throw error("missing field '" + what + "' in piece " + pieceWord);
        }
    }

    private void endNumber(String what, int i, String expected) throws ProtocolException {
        if (i < length && !isDelimiter(text[i])) {
            throw notNumber(what, i, expected);
        }
        pos = i;
    }

    private ProtocolException notNumber(String what, int i, String expected) {
        if (i < length) {
            char c = text[i];
            if (c > '~' || (c < ' ' && !isSpace(c))) {
                fieldStart = i;
                return badChar(c, "");
            }
        }
        return error(what + " is not " + expected + " in piece " + pieceWord);
    }

    private ProtocolException badChar(char c, String why) {
        if (c > '~' || (c < ' ' && !isSpace(c))) {
            return error(Kind.NON_ASCII, String.format("character 0x%02X is not printable ASCII", (int) c));
        }
        return error("bad prefix: " + why);
    }

    private void skipSpace() {
        while (pos < length && isSpace(text[pos])) {
            pos++;
        }
    }

    /** Bits 9 (tab), 10 (LF), 13 (CR) and 32 (space). */
    private static final long SPACE_BITS = (1L << '\t') | (1L << '\n') | (1L << '\r') | (1L << ' ');

    private static boolean isSpace(char c) {
        return c <= ' ' && (SPACE_BITS & (1L << c)) != 0;
    }

    private static boolean isDelimiter(char c) {
        return c == ';' || isSpace(c);
    }
}
