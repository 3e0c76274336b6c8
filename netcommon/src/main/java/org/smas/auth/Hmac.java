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
    /** Longest decimal text of a long: a sign and 19 digits. */
    private static final int MAX_DECIMAL = 20;

    private Hmac() {
    }

    /**
     * A fresh MAC instance keyed with {@code key}: the JDK's where C2 compiles it (with the CPU's SHA instructions,
     * about five times faster than any Java code), else {@link KeyedSha256} (C1 code alone, the processes of a local
     * match: no garbage, the pad blocks hashed once). Both give the same bytes.
     */
    static Mac keyed(byte[] key) {
        return CompilerCheck.C2_COMPILES ? jdkMac(key) : withOwnSha256(key);
    }

    /** A MAC over {@link KeyedSha256}, whatever the JVM. */
    static Mac withOwnSha256(byte[] key) {
        try {
            Mac mac = new Mac(new KeyedSha256(), null, ALGORITHM) { };
            mac.init(new SecretKeySpec(key, ALGORITHM));
            return mac;
        } catch (GeneralSecurityException e) {
            throw new IllegalStateException("HMAC-SHA256 is not available", e);
        }
    }

    private static Mac jdkMac(byte[] key) {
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

    /**
     * Feeds a part's length prefix, {@code length} in decimal ASCII and {@code ':'}, in one update (a
     * {@code Mac.update} per byte goes through the provider's whole call chain each time).
     */
    static void lengthPrefix(Mac mac, int length) {
        byte[] b = new byte[MAX_DECIMAL + 1];
        int at = writeDecimal(b, 0, length);
        b[at++] = ':';
        mac.update(b, 0, at);
    }

    /**
     * Feeds {@code value} as a part, as {@link #update} feeds {@code Long.toString(value)} (its length, ':' and its
     * digits), with no string and one update.
     */
    static void decimalPart(Mac mac, long value) {
        // the value goes to the end of one buffer first, so that its length can be written in front of it
        byte[] b = new byte[2 * MAX_DECIMAL + 1];
        int n = writeDecimal(b, MAX_DECIMAL + 1, value) - (MAX_DECIMAL + 1);
        int at = writeDecimal(b, 0, n);
        b[at++] = ':';
        System.arraycopy(b, MAX_DECIMAL + 1, b, at, n);
        mac.update(b, 0, at + n);
    }

    /** Writes {@code value} as {@code Long.toString} does into {@code b} from {@code at}; returns the end. */
    private static int writeDecimal(byte[] b, int at, long value) {
        if (value < 0) {
            if (value == Long.MIN_VALUE) {
                byte[] t = Long.toString(value).getBytes(StandardCharsets.US_ASCII);
                System.arraycopy(t, 0, b, at, t.length);
                return at + t.length;
            }
            b[at++] = '-';
            value = -value;
        }
        int digits = 1;
        for (long p = value; p >= 10; p /= 10) {
            digits++;
        }
        int end = at + digits;
        for (int i = end - 1; i >= at; i--) {
            b[i] = (byte) ('0' + value % 10);
            value /= 10;
        }
        return end;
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
