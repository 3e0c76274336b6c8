package org.smas.match.tournament;

import java.math.BigDecimal;
import java.math.RoundingMode;

/** CSV fields (RFC 4180 quoting) and locale-free numbers, the same on every machine. */
public final class Csv {
    private Csv() {
    }

    public static String field(String s) {
        if (s.indexOf(',') < 0 && s.indexOf('"') < 0 && s.indexOf('\n') < 0) {
            return s;
        }
        return '"' + s.replace("\"", "\"\"") + '"';
    }

    /** At most four decimals, no trailing zeros, no exponent. */
    public static String number(double v) {
        return BigDecimal.valueOf(round(v)).setScale(4, RoundingMode.HALF_EVEN).stripTrailingZeros().toPlainString();
    }

    static double round(double v) {
        return Math.round(v * 10_000) / 10_000.0;
    }
}
