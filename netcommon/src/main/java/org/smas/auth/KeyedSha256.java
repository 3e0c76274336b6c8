package org.smas.auth;

import java.security.InvalidKeyException;
import java.security.Key;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.security.spec.AlgorithmParameterSpec;
import javax.crypto.MacSpi;

/**
 * HMAC-SHA256 (RFC 2104) that hashes the key's two pad blocks once per key, not once per MAC: it keeps the SHA-256
 * states after {@code key ^ ipad} and {@code key ^ opad} and starts every MAC from copies of them. The JDK's HMAC
 * hashes both blocks again for every MAC; for a short message (an action) that is half of the work, and where the
 * JVM runs C1 code alone (the processes of a local match), SHA-256 has no CPU instructions to help. The MACs are
 * the same bytes: only the work differs.
 */
final class KeyedSha256 extends MacSpi {
    private static final int BLOCK = 64;
    private static final int LENGTH = 32;

    private MessageDigest innerStart;
    private MessageDigest outerStart;
    private MessageDigest inner;

    @Override
    protected int engineGetMacLength() {
        return LENGTH;
    }

    @Override
    protected void engineInit(Key key, AlgorithmParameterSpec params) throws InvalidKeyException {
        byte[] k = key == null ? null : key.getEncoded();
        if (k == null) {
            throw new InvalidKeyException("no key bytes");
        }
        if (k.length > BLOCK) {
            k = sha256().digest(k);
        }
        byte[] ipad = new byte[BLOCK];
        byte[] opad = new byte[BLOCK];
        for (int i = 0; i < BLOCK; i++) {
            byte b = i < k.length ? k[i] : 0;
            ipad[i] = (byte) (b ^ 0x36);
            opad[i] = (byte) (b ^ 0x5c);
        }
        innerStart = sha256();
        innerStart.update(ipad);
        outerStart = sha256();
        outerStart.update(opad);
        engineReset();
    }

    @Override
    protected void engineUpdate(byte input) {
        inner.update(input);
    }

    @Override
    protected void engineUpdate(byte[] input, int offset, int len) {
        inner.update(input, offset, len);
    }

    @Override
    protected byte[] engineDoFinal() {
        byte[] innerHash = inner.digest();
        MessageDigest outer = copy(outerStart);
        outer.update(innerHash);
        byte[] mac = outer.digest();
        engineReset();
        return mac;
    }

    @Override
    protected void engineReset() {
        inner = copy(innerStart);
    }

    private static MessageDigest sha256() {
        try {
            return MessageDigest.getInstance("SHA-256");
        } catch (NoSuchAlgorithmException e) {
            throw new IllegalStateException("SHA-256 is not available", e);
        }
    }

    private static MessageDigest copy(MessageDigest d) {
        try {
            return (MessageDigest) d.clone();
        } catch (CloneNotSupportedException e) {
            throw new IllegalStateException("SHA-256 digests cannot be copied", e);
        }
    }
}
