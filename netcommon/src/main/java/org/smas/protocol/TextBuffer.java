package org.smas.protocol;

import java.nio.charset.StandardCharsets;
import java.util.Arrays;

/**
 * A growable ASCII byte buffer for the encoder: appends numbers without temporary strings, and hands the
 * result over as a String (one array copy, compact strings) or as bytes. Not thread-safe.
 */
final class TextBuffer {
    private static final byte[] TENS = new byte[100];
    private static final byte[] ONES = new byte[100];
    private static final long[] POW10 = new long[19];

    static {
        for (int i = 0; i < 100; i++) {
            TENS[i] = (byte) ('0' + i / 10);
            ONES[i] = (byte) ('0' + i % 10);
        }
        long p = 1;
        for (int i = 0; i < POW10.length; i++) {
            POW10[i] = p;
            p *= 10;
        }
    }

    private byte[] bytes = new byte[1024];
    private int length;

    void clear() {
        length = 0;
    }

    int length() {
        return length;
    }

    void copyTo(StringBuilder out) {
        out.append(toString());
    }

    void copyTo(AsciiSink out) {
        out.write(bytes, 0, length);
    }

    byte[] toBytes() {
        return Arrays.copyOf(bytes, length);
    }

    @Override
    public String toString() {
        return new String(bytes, 0, length, StandardCharsets.ISO_8859_1);
    }

    /** Makes room for {@code extra} more characters. */
    byte[] reserve(int extra) {
        if (length + extra > bytes.length) {
            bytes = Arrays.copyOf(bytes, Math.max(bytes.length * 2, length + extra));
        }
        return bytes;
    }

    int position() {
        return length;
    }

    void advance(int n) {
        length += n;
    }

    /** Appends an ASCII character. */
    TextBuffer append(char c) {
        reserve(1)[length++] = (byte) c;
        return this;
    }

    /** Appends a string the caller has checked to be ASCII. */
    TextBuffer append(String s) {
        int n = s.length();
        byte[] a = reserve(n);
        for (int i = 0; i < n; i++) {
            a[length + i] = (byte) s.charAt(i);
        }
        length += n;
        return this;
    }

    TextBuffer append(int v) {
        return append((long) v);
    }

    TextBuffer append(long v) {
        if (v < 0) {
            if (v == Long.MIN_VALUE) {
                return append(Long.toString(v));
            }
            append('-');
            v = -v;
        }
        int n = digitCount(v);
        writeDigits(v, reserve(n), length + n);
        length += n;
        return this;
    }

    /** Decimal digits of {@code v >= 0} (1 for 0). */
    static int digitCount(long v) {
        // floor(log10(2) * bit length) is the count or one less
        int n = ((64 - Long.numberOfLeadingZeros(v)) * 1233) >>> 12;
        return n < 19 && v >= POW10[n] ? n + 1 : Math.max(n, 1);
    }

    /** Writes the digits of {@code v >= 0} so that the last one lands at {@code end - 1}. */
    static void writeDigits(long v, byte[] a, int end) {
        // eight digits at a time while the rest does not fit an int; v / 10^8 as a multiplication, exact for
        // every v >= 0 (the JIT divides longs by constants slowly)
        while (v > Integer.MAX_VALUE) {
            long q = Math.multiplyHigh(v, 6_189_700_196_426_901_375L) >>> 25;
            end -= 8;
            writeEight((int) (v - q * 100_000_000), a, end);
            v = q;
        }
        int x = (int) v;
        while (x >= 100) {
            int q = x / 100;
            int r = x - q * 100;
            a[--end] = ONES[r];
            a[--end] = TENS[r];
            x = q;
        }
        if (x >= 10) {
            a[--end] = ONES[x];
            a[--end] = TENS[x];
        } else {
            a[--end] = (byte) ('0' + x);
        }
    }

    /** Writes {@code 0 <= y < 10^8} as exactly eight digits at {@code a[p, p + 8)}; two independent halves. */
    private static void writeEight(int y, byte[] a, int p) {
        int hi = y / 10_000;
        int lo = y - hi * 10_000;
        int h1 = hi / 100;
        int h2 = hi - h1 * 100;
        int l1 = lo / 100;
        int l2 = lo - l1 * 100;
        a[p] = TENS[h1];
        a[p + 1] = ONES[h1];
        a[p + 2] = TENS[h2];
        a[p + 3] = ONES[h2];
        a[p + 4] = TENS[l1];
        a[p + 5] = ONES[l1];
        a[p + 6] = TENS[l2];
        a[p + 7] = ONES[l2];
    }
}
