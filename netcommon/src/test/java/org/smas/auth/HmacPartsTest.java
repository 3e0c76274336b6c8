package org.smas.auth;

import static org.assertj.core.api.Assertions.assertThat;

import javax.crypto.Mac;
import org.junit.jupiter.api.Test;

/** The MAC inputs fed without strings are byte for byte those the documented text form gives. */
class HmacPartsTest {
    private static final byte[] KEY = "a key of the test".getBytes(java.nio.charset.StandardCharsets.US_ASCII);

    @Test
    void aNumberPartIsItsDecimalTextWithItsLengthPrefix() {
        long[] values = {0, 7, 9, 10, 99, 100, 12345, 1_700_000_000_000L, Long.MAX_VALUE, -1, -10, -98765,
            Long.MIN_VALUE};
        for (long v : values) {
            Mac fed = Hmac.keyed(KEY);
            Hmac.decimalPart(fed, v);
            assertThat(fed.doFinal()).as("value %d", v).isEqualTo(Hmac.of(KEY, Long.toString(v)));
        }
    }

    @Test
    void aLengthPrefixIsTheLengthInDecimalAndAColon() {
        for (int n : new int[] {0, 5, 9, 10, 64, 99, 100, 999, 1000, 65_507, Integer.MAX_VALUE}) {
            Mac fed = Hmac.keyed(KEY);
            Hmac.lengthPrefix(fed, n);
            Mac text = Hmac.keyed(KEY);
            text.update((n + ":").getBytes(java.nio.charset.StandardCharsets.US_ASCII));
            assertThat(fed.doFinal()).as("length %d", n).isEqualTo(text.doFinal());
        }
    }

    @Test
    void theKeptPadStatesGiveTheJdksHmacForEveryKeyLengthAndOneMacAfterAnother() throws Exception {
        for (int keyLength : new int[] {1, 32, 63, 64, 65, 200}) {
            byte[] key = new byte[keyLength];
            for (int i = 0; i < keyLength; i++) {
                key[i] = (byte) (i * 31 + keyLength);
            }
            Mac ours = Hmac.withOwnSha256(key);
            Mac jdk = Mac.getInstance("HmacSHA256");
            jdk.init(new javax.crypto.spec.SecretKeySpec(key, "HmacSHA256"));
            for (int n : new int[] {0, 1, 55, 56, 64, 100, 775, 3000}) {
                byte[] message = new byte[n];
                for (int i = 0; i < n; i++) {
                    message[i] = (byte) (i ^ n);
                }
                ours.update(message, 0, n / 2);
                ours.update(message, n / 2, n - n / 2);
                assertThat(ours.doFinal()).as("key %d, message %d", keyLength, n).isEqualTo(jdk.doFinal(message));
            }
        }
    }
}
