package org.smas.protocol;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;

class TextBufferTest {
    private static String text(long v) {
        TextBuffer b = new TextBuffer();
        b.append(v);
        return b.toString();
    }

    @Test
    void integersOfEveryLengthMatchLongToString() {
        long[] edges = {0, 9, 10, 99, 100, 2_147_483_647L, 2_147_483_648L, 99_999_999L, 100_000_000L,
                9_999_999_999_999_999L, Long.MAX_VALUE, -1, Long.MIN_VALUE, -2_147_483_649L};
        for (long v : edges) {
            assertThat(text(v)).isEqualTo(Long.toString(v));
        }
        SplittableRandom rnd = new SplittableRandom(5);
        for (int i = 0; i < 200_000; i++) {
            long v = rnd.nextLong() >>> rnd.nextInt(64);
            assertThat(text(v)).isEqualTo(Long.toString(v));
        }
    }

    @Test
    void digitCountIsExactAtEveryPowerOfTen() {
        long p = 1;
        for (int n = 1; n <= 19; n++) {
            assertThat(TextBuffer.digitCount(p)).as("10^%d", n - 1).isEqualTo(n);
            assertThat(TextBuffer.digitCount(p - 1)).isEqualTo(Math.max(1, n - 1));
            if (n < 19) {
                p *= 10;
            }
        }
        assertThat(TextBuffer.digitCount(Long.MAX_VALUE)).isEqualTo(19);
    }
}
