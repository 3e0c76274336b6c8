package org.smas.auth;

import java.nio.charset.StandardCharsets;
import java.security.GeneralSecurityException;
import java.security.MessageDigest;
import java.security.SecureRandom;
import javax.crypto.Mac;
import javax.crypto.spec.SecretKeySpec;

/**
 * HMAC-SHA256 from the JDK ({@code javax.crypto}), over length-prefixed parts so that no two different part lists
 * give the same input, and the hex forms used on the wire.
 */
public final class Hmac {
    static final String ALGORITHM = "HmacSHA256";
    private static final char[] HEX = "0123456789abcdef".toCharArray();
    private static final SecureRandom RANDOM = new SecureRandom();

    private Hmac() {
    }

    /** A fresh MAC instance keyed with {@code key}. */
    static Mac keyed(byte[] key) {
        try {
            Mac mac = Mac.getInstance(ALGORITHM);
            mac.init(new SecretKeySpec(key, ALGORITHM));
            return mac;
        } catch (GeneralSecurityException e) {
            throw new IllegalStateException("HMAC-SHA256 is not available", e);
        }
    }

    /** HMAC-SHA256 under {@code key} of the parts, each written as its length, ':' and its ASCII bytes. */
    static byte[] of(byte[] key, String... parts) {
        Mac mac = keyed(key);
        for (String p : parts) {
            update(mac, p);
        }
        return mac.doFinal();
    }

    static void update(Mac mac, String part) {
        byte[] b = part.getBytes(StandardCharsets.US_ASCII);
        mac.update(Integer.toString(b.length).getBytes(StandardCharsets.US_ASCII));
        mac.update((byte) ':');
        mac.update(b);
    }

    /** Feeds a part's length prefix, {@code length} in decimal ASCII and {@code ':'}, without allocating. */
    static void lengthPrefix(Mac mac, int length) {
        int digits = 1;
        for (int p = length; p >= 10; p /= 10) {
            digits *= 10;
        }
        for (; digits > 0; digits /= 10) {
            mac.update((byte) ('0' + length / digits % 10));
        }
        mac.update((byte) ':');
    }

    /**
     * Constant-time: whether {@code hex} is exactly the first {@code bytes} bytes of {@code mac} as lower-case hex
     * (what {@link #hex} writes), without building the expected text.
     */
    static boolean sameHex(byte[] mac, int bytes, String hex) {
        if (hex == null || hex.length() != 2 * bytes) {
            return false;
        }
        int diff = 0;
        for (int i = 0; i < bytes; i++) {
            diff |= hex.charAt(2 * i) ^ HEX[(mac[i] >> 4) & 0xF];
            diff |= hex.charAt(2 * i + 1) ^ HEX[mac[i] & 0xF];
        }
        return diff == 0;
    }

    /** The first {@code bytes} bytes of {@code mac} as lower-case hex. */
    static String hex(byte[] mac, int bytes) {
        char[] out = new char[bytes * 2];
        for (int i = 0; i < bytes; i++) {
            out[2 * i] = HEX[(mac[i] >> 4) & 0xF];
            out[2 * i + 1] = HEX[mac[i] & 0xF];
        }
        return new String(out);
    }

    /** Constant-time comparison of two hex strings. */
    static boolean sameHex(String expected, String given) {
        return given != null && MessageDigest.isEqual(expected.getBytes(StandardCharsets.US_ASCII),
                given.getBytes(StandardCharsets.US_ASCII));
    }

    /** A fresh random nonce: 16 bytes from a {@link SecureRandom}, as 32 hex digits. */
    public static String nonce() {
        byte[] b = new byte[16];
        RANDOM.nextBytes(b);
        return hex(b, b.length);
    }
}
