package org.smas.protocol;

import java.math.BigInteger;

/**
 * Correctly rounded conversion of a decimal {@code m × 10^e} to the nearest double, without building a
 * String: Clinger's exact fast path for short values, else the Eisel–Lemire algorithm over a 128-bit
 * table of powers of ten. Returns {@link #UNDECIDED} in the rare cases the algorithm cannot decide; the
 * caller then falls back to {@link Double#parseDouble}.
 */
final class DecimalToDouble {
    /** Returned when the fast algorithms cannot decide; never a real result (results are never NaN). */
    static final double UNDECIDED = Double.NaN;

    private static final int MIN_EXP10 = -342;
    private static final int MAX_EXP10 = 308;
    /** High and low halves of the truncated 128-bit normalised mantissa of 10^q, q = MIN_EXP10..MAX_EXP10. */
    private static final long[] HI = new long[MAX_EXP10 - MIN_EXP10 + 1];
    private static final long[] LO = new long[MAX_EXP10 - MIN_EXP10 + 1];
    private static final double[] EXACT_POW10 = new double[23];

    static {
        BigInteger five = BigInteger.valueOf(5);
        for (int q = MIN_EXP10; q <= MAX_EXP10; q++) {
            BigInteger c;
            if (q >= 0) {
                BigInteger p = five.pow(q);
                int bl = p.bitLength();
                c = bl <= 128 ? p.shiftLeft(128 - bl) : p.shiftRight(bl - 128);
            } else {
                BigInteger p = five.pow(-q);
                c = BigInteger.ONE.shiftLeft(p.bitLength() + 127).divide(p);
            }
            HI[q - MIN_EXP10] = c.shiftRight(64).longValue();
            LO[q - MIN_EXP10] = c.longValue();
        }
        double p = 1;
        for (int i = 0; i < EXACT_POW10.length; i++) {
            EXACT_POW10[i] = p;
            p *= 10;
        }
    }

    private DecimalToDouble() {
    }

    /**
     * The double nearest to {@code mantissa × 10^exp10}, mantissa read as unsigned (at most 19 digits), or
     * {@link #UNDECIDED}.
     */
    static double toDouble(long mantissa, int exp10) {
        if (mantissa == 0) {
            return 0.0;
        }
        if (mantissa > 0 && mantissa <= (1L << 53) && exp10 >= -22 && exp10 <= 22) {
            double d = mantissa;
            return exp10 < 0 ? d / EXACT_POW10[-exp10] : d * EXACT_POW10[exp10];
        }
        return eiselLemire(mantissa, exp10);
    }

    private static double eiselLemire(long man, int exp10) {
        if (exp10 < MIN_EXP10 || exp10 > MAX_EXP10) {
            return UNDECIDED;
        }
        int clz = Long.numberOfLeadingZeros(man);
        man <<= clz;
        long retExp2 = (long) ((217706 * exp10 >> 16) + 64 + 1023) - clz;
        int idx = exp10 - MIN_EXP10;
        long hiPow = HI[idx];
        long xHi = unsignedMultiplyHigh(man, hiPow);
        long xLo = man * hiPow;
        if ((xHi & 0x1FF) == 0x1FF && Long.compareUnsigned(xLo + man, man) < 0) {
            long loPow = LO[idx];
            long yHi = unsignedMultiplyHigh(man, loPow);
            long yLo = man * loPow;
            long mergedHi = xHi;
            long mergedLo = xLo + yHi;
            if (Long.compareUnsigned(mergedLo, xLo) < 0) {
                mergedHi++;
            }
            if ((mergedHi & 0x1FF) == 0x1FF && mergedLo == -1L && Long.compareUnsigned(yLo + man, man) < 0) {
                return UNDECIDED;
            }
            xHi = mergedHi;
            xLo = mergedLo;
        }
        long msb = xHi >>> 63;
        long retMantissa = xHi >>> (msb + 9);
        retExp2 -= 1 ^ msb;
        if (xLo == 0 && (xHi & 0x1FF) == 0 && (retMantissa & 3) == 1) {
            return UNDECIDED;
        }
        retMantissa += retMantissa & 1;
        retMantissa >>>= 1;
        if ((retMantissa >>> 53) != 0) {
            retMantissa >>>= 1;
            retExp2 += 1;
        }
        if (Long.compareUnsigned(retExp2 - 1, 0x7FF - 1) >= 0) {
            return UNDECIDED;
        }
        return Double.longBitsToDouble(retExp2 << 52 | retMantissa & 0x000F_FFFF_FFFF_FFFFL);
    }

    private static long unsignedMultiplyHigh(long a, long b) {
        return Math.multiplyHigh(a, b) + ((a >> 63) & b) + ((b >> 63) & a);
    }
}
