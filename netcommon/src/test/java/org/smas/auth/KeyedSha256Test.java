package org.smas.auth;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.charset.StandardCharsets;
import java.util.HexFormat;
import javax.crypto.Mac;
import javax.crypto.spec.SecretKeySpec;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;
import net.jqwik.api.constraints.Size;
import org.junit.jupiter.api.Test;

/** Our HMAC-SHA256 ({@link KeyedSha256} over {@link Sha256}) gives the JDK's MACs, however its input is cut up. */
class KeyedSha256Test {

    /** RFC 4231, test cases 1, 2 and 6 (the last with a key longer than a block). */
    @Test
    void givesTheRfc4231Macs() {
        assertThat(mac(repeat((byte) 0x0b, 20), ascii("Hi There")))
                .isEqualTo("b0344c61d8db38535ca8afceaf0bf12b881dc200c9833da726e9376c2e32cff7");
        assertThat(mac(ascii("Jefe"), ascii("what do ya want for nothing?")))
                .isEqualTo("5bdcc146bf60754e6a042426089575c75a003f089d2739839dec58b964ec3843");
        assertThat(mac(repeat((byte) 0xaa, 131), ascii("Test Using Larger Than Block-Size Key - Hash Key First")))
                .isEqualTo("60e431591ee0b67f0d8a26aacbf5b77f8e0bc6213728c5140546040f0ee37f54");
    }

    @Property(tries = 300)
    void givesTheJdksMacForAnyKeyMessageAndCuts(@ForAll @Size(min = 1, max = 150) byte[] key,
            @ForAll @Size(max = 400) byte[] message, @ForAll @IntRange(min = 1, max = 130) int piece,
            @ForAll boolean byteByByteAtTheStart) throws Exception {
        Mac ours = Hmac.withOwnSha256(key);
        Mac jdk = Mac.getInstance("HmacSHA256");
        jdk.init(new SecretKeySpec(key, "HmacSHA256"));
        byte[] expected = jdk.doFinal(message);
        for (int round = 0; round < 2; round++) { // the second MAC starts from the kept states again
            int at = 0;
            if (byteByByteAtTheStart) {
                for (; at < Math.min(piece, message.length); at++) {
                    ours.update(message[at]);
                }
            }
            for (; at < message.length; at += piece) {
                ours.update(message, at, Math.min(piece, message.length - at));
            }
            assertThat(ours.doFinal()).isEqualTo(expected);
        }
    }

    @Test
    void aResetForgetsWhatWasFed() throws Exception {
        byte[] key = ascii("a key");
        Mac ours = Hmac.withOwnSha256(key);
        ours.update(ascii("bytes that a reset throws away, more than a block of them: ......................"));
        ours.reset();
        Mac jdk = Mac.getInstance("HmacSHA256");
        jdk.init(new SecretKeySpec(key, "HmacSHA256"));
        assertThat(ours.doFinal(ascii("kept"))).isEqualTo(jdk.doFinal(ascii("kept")));
    }

    @Test
    void onlyAJvmWithC2GetsTheJdksHmac() {
        assertThat(CompilerCheck.compilesWithC2("4")).isTrue();
        assertThat(CompilerCheck.compilesWithC2("1")).isFalse();
        assertThat(CompilerCheck.compilesWithC2("3")).isFalse();
        // the JDK's MAC comes from a provider; ours is made without one
        assertThat(Hmac.keyed(ascii("k")).getProvider() != null).isEqualTo(CompilerCheck.C2_COMPILES);
        assertThat(Hmac.withOwnSha256(ascii("k")).getProvider()).isNull();
    }

    private static String mac(byte[] key, byte[] message) {
        return HexFormat.of().formatHex(Hmac.withOwnSha256(key).doFinal(message));
    }

    private static byte[] repeat(byte b, int n) {
        byte[] out = new byte[n];
        java.util.Arrays.fill(out, b);
        return out;
    }

    private static byte[] ascii(String s) {
        return s.getBytes(StandardCharsets.US_ASCII);
    }
}
