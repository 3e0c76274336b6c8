package org.smas.protocol;

import java.math.BigInteger;

/**
 * Writes a double as the shortest decimal that reads back to the same bits (Giulietti's Schubfach
 * algorithm), in the layout of {@link Double#toString} from Java 19 on: plain {@code 0.001 … 9999999.0}
 * for 10^-3 ≤ |v| < 10^7, else {@code d.dddE±n}. Java 17's own {@code Double.toString} is slower and
 * occasionally one digit longer, so the codec does not use it.
 */
final class ShortestDouble {
    private static final int P = 53;
    private static final int Q_MIN = -1074;
    private static final int K_MIN = -324;
    private static final int K_MAX = 292;
    private static final long C_MIN = 1L << (P - 1);
    private static final long C_TINY = 3;
    private static final long T_MASK = (1L << (P - 1)) - 1;
    private static final long MASK_63 = (1L << 63) - 1;
    /** g(k) = floor(10^-k 2^-r) + 1 with 2^125 ≤ 10^-k 2^-r < 2^126, split into 63-bit halves. */
    private static final long[] G1 = new long[K_MAX - K_MIN + 1];
    private static final long[] G0 = new long[K_MAX - K_MIN + 1];

    static {
        BigInteger mask63 = BigInteger.ONE.shiftLeft(63).subtract(BigInteger.ONE);
        for (int k = K_MIN; k <= K_MAX; k++) {
            int e = -k;
            BigInteger floor;
            if (e >= 0) {
                BigInteger p = BigInteger.TEN.pow(e);
                int r = p.bitLength() - 126;
                floor = r >= 0 ? p.shiftRight(r) : p.shiftLeft(-r);
            } else {
                BigInteger p = BigInteger.TEN.pow(-e);
                floor = BigInteger.ONE.shiftLeft(125 + p.bitLength()).divide(p);
            }
            BigInteger g = floor.add(BigInteger.ONE);
            G1[k - K_MIN] = g.shiftRight(63).longValueExact();
            G0[k - K_MIN] = g.and(mask63).longValue();
        }
    }

    private ShortestDouble() {
    }

    /** Appends the shortest round-trip text of a finite {@code v}. */
    static void append(double v, TextBuffer out) {
        long bits = Double.doubleToRawLongBits(v);
        long t = bits & T_MASK;
        int bq = (int) (bits >>> (P - 1)) & 0x7FF;
        if (bq == 0x7FF) {
            throw new IllegalArgumentException("not a finite number: " + v);
        }
        if (bits < 0) {
            out.append('-');
        }
        if (bq != 0) {
            int mq = -Q_MIN + 1 - bq;
            long c = C_MIN | t;
            if (0 < mq && mq < P) {
                long f = c >> mq;
                if (f << mq == c) {
                    write(f, 0, out);
                    return;
                }
            }
            toDecimal(-mq, c, 0, out);
        } else if (t != 0) {
            if (t < C_TINY) {
                toDecimal(Q_MIN, 10 * t, -1, out);
            } else {
                toDecimal(Q_MIN, t, 0, out);
            }
        } else {
            out.append("0.0");
        }
    }

    private static void toDecimal(int q, long c, int dk, TextBuffer out) {
        int odd = (int) c & 1;
        long cb = c << 2;
        long cbr = cb + 2;
        long cbl;
        int k;
        if (c != C_MIN || q == Q_MIN) {
            cbl = cb - 2;
            k = flog10pow2(q);
        } else {
            cbl = cb - 1;
            k = flog10threeQuartersPow2(q);
        }
        int h = q + flog2pow10(-k) + 2;
        long g1 = G1[k - K_MIN];
        long g0 = G0[k - K_MIN];
        long vb = rop(g1, g0, cb << h);
        long vbl = rop(g1, g0, cbl << h);
        long vbr = rop(g1, g0, cbr << h);
        long s = vb >> 2;
        if (s >= 100) {
            long sp10 = 10 * Math.multiplyHigh(s, 115_292_150_460_684_698L << 4);
            long tp10 = sp10 + 10;
            boolean upin = vbl + odd <= sp10 << 2;
            boolean wpin = (tp10 << 2) + odd <= vbr;
            if (upin != wpin) {
                write(upin ? sp10 : tp10, k, out);
                return;
            }
        }
        long tt = s + 1;
        boolean uin = vbl + odd <= s << 2;
        boolean win = (tt << 2) + odd <= vbr;
        if (uin != win) {
            write(uin ? s : tt, k + dk, out);
            return;
        }
        long cmp = vb - ((s + tt) << 1);
        write(cmp < 0 || cmp == 0 && (s & 1) == 0 ? s : tt, k + dk, out);
    }

    private static long rop(long g1, long g0, long cp) {
        long x1 = Math.multiplyHigh(g0, cp);
        long y0 = g1 * cp;
        long y1 = Math.multiplyHigh(g1, cp);
        long z = (y0 >>> 1) + x1;
        long vbp = y1 + (z >>> 63);
        return vbp | ((z & MASK_63) + MASK_63) >>> 63;
    }

    private static int flog10pow2(int e) {
        return (int) (e * 661_971_961_083L >> 41);
    }

    private static int flog10threeQuartersPow2(int e) {
        return (int) (e * 661_971_961_083L + -274_743_187_321L >> 41);
    }

    private static int flog2pow10(int e) {
        return (int) (e * 913_124_641_741L >> 38);
    }

    /** Writes f × 10^e (f > 0) in the Double.toString layout, straight into the buffer. */
    private static void write(long f, int e, TextBuffer out) {
        while (f % 10 == 0) {
            f /= 10;
            e++;
        }
        int len = TextBuffer.digitCount(f);
        int exp = e + len - 1;
        byte[] a = out.reserve(len + 8);
        int p = out.position();
        if (exp >= 0 && exp < 7) {
            int intDigits = exp + 1;
            if (len <= intDigits) {
                TextBuffer.writeDigits(f, a, p + len);
                for (int i = len; i < intDigits; i++) {
                    a[p + i] = (byte) '0';
                }
                a[p + intDigits] = (byte) '.';
                a[p + intDigits + 1] = (byte) '0';
                out.advance(intDigits + 2);
            } else {
                // digits one place to the right, then pull the integer digits left over the point
                TextBuffer.writeDigits(f, a, p + len + 1);
                System.arraycopy(a, p + 1, a, p, intDigits);
                a[p + intDigits] = (byte) '.';
                out.advance(len + 1);
            }
        } else if (exp < 0 && exp >= -3) {
            a[p] = (byte) '0';
            a[p + 1] = (byte) '.';
            int zeros = -exp - 1;
            for (int i = 0; i < zeros; i++) {
                a[p + 2 + i] = (byte) '0';
            }
            TextBuffer.writeDigits(f, a, p + 2 + zeros + len);
            out.advance(2 + zeros + len);
        } else {
            TextBuffer.writeDigits(f, a, p + 1 + len);
            a[p] = a[p + 1];
            a[p + 1] = (byte) '.';
            int n = len + 1;
            if (len == 1) {
                a[p + 2] = (byte) '0';
                n++;
            }
            out.advance(n);
            out.append('E').append(exp);
        }
    }
}
