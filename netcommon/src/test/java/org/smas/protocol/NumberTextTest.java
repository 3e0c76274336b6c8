package org.smas.protocol;

import static org.assertj.core.api.Assertions.assertThat;

import java.math.BigDecimal;
import java.math.MathContext;
import java.math.RoundingMode;
import java.util.SplittableRandom;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/**
 * The number text the codec writes is the shortest that reads back to the same bits, and the closest
 * such; the number reader agrees with {@link Double#parseDouble} bit for bit. Both are checked against
 * BigDecimal arithmetic, not against the codec's own output.
 */
class NumberTextTest {

    static String write(double v) {
        TextBuffer buf = new TextBuffer();
        ShortestDouble.append(v, buf);
        StringBuilder sb = new StringBuilder();
        buf.copyTo(sb);
        return sb.toString();
    }

    static double read(String s) throws ProtocolException {
        return ((RobotAction) new ProtocolCodec().decode("CH 7;TAG 1;ID 6 " + s + " 1 10;")).steer();
    }

    /** Significant digits of a decimal text (no sign, point, exponent or leading/trailing zeros). */
    static String digits(String s) {
        String mantissa = s.replace("-", "").split("E")[0].replace(".", "");
        mantissa = mantissa.replaceFirst("^0+", "");
        return mantissa.replaceFirst("0+$", "");
    }

    static void assertShortestAndClosest(double v) {
        String text = write(v);
        assertThat(Double.parseDouble(text)).as(text).isEqualTo(v);
        BigDecimal exact = new BigDecimal(v);
        int n = Math.max(1, digits(text).length());
        if (v != 0 && n > 2) {
            // no decimal with one digit fewer reads back to v (two digits are as short as "d.0": the tiniest
            // subnormals print two, like Double.toString's 4.9E-324)
            MathContext shorter = new MathContext(n - 1, RoundingMode.FLOOR);
            assertThat(new BigDecimal(v, shorter).doubleValue()).as("%s has a shorter floor", text).isNotEqualTo(v);
            MathContext shorterUp = new MathContext(n - 1, RoundingMode.CEILING);
            assertThat(new BigDecimal(v, shorterUp).doubleValue()).as("%s has a shorter ceiling", text).isNotEqualTo(v);
        }
        if (v != 0 && (Double.doubleToRawLongBits(v) & 0x000F_FFFF_FFFF_FFFFL) != 0) {
            // away from powers of two the rounding interval is symmetric: the nearest n-digit decimal is chosen
            BigDecimal nearest = exact.round(new MathContext(n, RoundingMode.HALF_EVEN));
            if (nearest.doubleValue() == v) {
                assertThat(new BigDecimal(text).compareTo(nearest)).as("%s vs nearest %s", text, nearest).isZero();
            }
        }
    }

    @ParameterizedTest
    @ValueSource(doubles = {0.0, -0.0, 1.0, -1.5, 0.1, 0.2, 0.3, 1.0E-5, 1.0E7, 9999999.0, 0.001, 1.0E23, 2.0E-3,
            Double.MIN_VALUE, Double.MIN_NORMAL, Double.MAX_VALUE, 4.35E-322, 2.2250738585072009E-308,
            5.0E-324, 9007199254740993.0, 3.141592653589793, 5.988476206608273, 3.1526711628916387E25,
            2.82879384806159E17, 1.0E-323, 123456.789, Math.PI * 1e100, Math.E * 1e-100})
    void specialAndKnownHardValues(double v) throws Exception {
        assertShortestAndClosest(v);
        assertThat(Double.doubleToRawLongBits(read(write(v)))).isEqualTo(Double.doubleToRawLongBits(v));
    }

    @Test
    void layoutFollowsDoubleToString() {
        assertThat(write(100.0)).isEqualTo("100.0");
        assertThat(write(1234567.0)).isEqualTo("1234567.0");
        assertThat(write(12345678.0)).isEqualTo("1.2345678E7");
        assertThat(write(0.00123)).isEqualTo("0.00123");
        assertThat(write(0.000123)).isEqualTo("1.23E-4");
        assertThat(write(-2.5E-10)).isEqualTo("-2.5E-10");
        assertThat(write(1.0E100)).isEqualTo("1.0E100");
    }

    @Test
    void randomBitPatternsWriteShortestAndReadBackExactly() throws Exception {
        SplittableRandom rnd = new SplittableRandom(20_240_601);
        for (int i = 0; i < 100_000; i++) {
            double v = Double.longBitsToDouble(rnd.nextLong());
            if (!Double.isFinite(v)) {
                continue;
            }
            assertShortestAndClosest(v);
            String text = write(v);
            assertThat(Double.doubleToRawLongBits(read(text))).as(text).isEqualTo(Double.doubleToRawLongBits(v));
            String java = Double.toString(v);
            assertThat(Double.doubleToRawLongBits(read(java))).as(java).isEqualTo(Double.doubleToRawLongBits(v));
        }
    }

    @Test
    void fieldRangeValuesOfEveryLength() throws Exception {
        SplittableRandom rnd = new SplittableRandom(7);
        for (int i = 0; i < 100_000; i++) {
            double v = (rnd.nextDouble() - 0.5) * 4;
            if (i % 3 == 0) {
                v = Math.round(v * 1e4) / 1e4; // short decimals like the design's examples
            }
            assertShortestAndClosest(v);
            assertThat(read(write(v))).isEqualTo(v);
        }
    }

    @Provide
    Arbitrary<String> decimalTexts() {
        Arbitrary<String> intPart = Arbitraries.strings().withCharRange('0', '9').ofMinLength(1).ofMaxLength(25);
        Arbitrary<String> fracPart = Arbitraries.strings().withCharRange('0', '9').ofMinLength(0).ofMaxLength(25);
        Arbitrary<Integer> exp = Arbitraries.integers().between(-340, 320);
        return net.jqwik.api.Combinators.combine(Arbitraries.of("", "-", "+"), intPart, fracPart, exp,
                        Arbitraries.of(true, false))
                .as((sign, i, f, e, withExp) -> sign + i + (f.isEmpty() ? "" : "." + f) + (withExp ? "e" + e : ""));
    }

    @Property(tries = 3000)
    void readingAgreesWithParseDouble(@ForAll("decimalTexts") String text) throws Exception {
        double expected = Double.parseDouble(text);
        if (Double.isInfinite(expected)) {
            return;
        }
        assertThat(Double.doubleToRawLongBits(read(text))).as(text).isEqualTo(Double.doubleToRawLongBits(expected));
    }
}
