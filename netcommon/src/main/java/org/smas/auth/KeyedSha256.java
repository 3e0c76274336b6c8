package org.smas.auth;

import java.security.InvalidKeyException;
import java.security.Key;
import java.security.spec.AlgorithmParameterSpec;
import java.util.Arrays;
import javax.crypto.MacSpi;

/**
 * HMAC-SHA256 (RFC 2104) that hashes the key's two pad blocks once per key, not once per MAC: it keeps the SHA-256
 * states after {@code key ^ ipad} and {@code key ^ opad} and starts every MAC from copies of them. The JDK's HMAC
 * hashes both blocks again for every MAC; for a short message (an action) that is half of the work. The states are
 * {@link Sha256}'s eight words, so a MAC allocates only its result: a match's processes make tens of MACs a tick, and
 * where they run C1 code alone a JDK digest would cost a native copy and about 1 KB of garbage for each
 * (docs/ARCHITECTURE.md, "The young generation, and where the secret's cost went"). The MACs are the same bytes:
 * only the work differs.
 */
final class KeyedSha256 extends MacSpi {
    private static final int LENGTH_AT = Sha256.BLOCK - Long.BYTES;

    private final Sha256 sha = new Sha256();
    private final int[] innerStart = new int[Sha256.WORDS];
    private final int[] outerStart = new int[Sha256.WORDS];
    private final int[] state = new int[Sha256.WORDS];
    /** The message bytes not yet hashed (fewer than a block), then the padding. */
    private final byte[] block = new byte[Sha256.BLOCK];
    private int buffered;
    /** Bytes of the inner hash's input so far, the pad block included. */
    private long length;

    @Override
    protected int engineGetMacLength() {
        return Sha256.LENGTH;
    }

    @Override
    protected void engineInit(Key key, AlgorithmParameterSpec params) throws InvalidKeyException {
        byte[] k = key == null ? null : key.getEncoded();
        if (k == null) {
            throw new InvalidKeyException("no key bytes");
        }
        if (k.length > Sha256.BLOCK) {
            k = digest(k);
        }
        padState(k, (byte) 0x36, innerStart);
        padState(k, (byte) 0x5c, outerStart);
        engineReset();
    }

    @Override
    protected void engineUpdate(byte input) {
        block[buffered++] = input;
        length++;
        if (buffered == Sha256.BLOCK) {
            sha.compress(state, block, 0);
            buffered = 0;
        }
    }

    @Override
    protected void engineUpdate(byte[] input, int offset, int len) {
        length += len;
        if (buffered > 0) {
            int n = Math.min(Sha256.BLOCK - buffered, len);
            System.arraycopy(input, offset, block, buffered, n);
            buffered += n;
            offset += n;
            len -= n;
            if (buffered < Sha256.BLOCK) {
                return;
            }
            sha.compress(state, block, 0);
            buffered = 0;
        }
        for (; len >= Sha256.BLOCK; offset += Sha256.BLOCK, len -= Sha256.BLOCK) {
            sha.compress(state, input, offset);
        }
        System.arraycopy(input, offset, block, 0, len);
        buffered = len;
    }

    @Override
    protected byte[] engineDoFinal() {
        finish(length);
        // The outer hash: the opad state, then the inner digest in one final block.
        Sha256.write(state, block, 0);
        buffered = Sha256.LENGTH;
        System.arraycopy(outerStart, 0, state, 0, Sha256.WORDS);
        finish(Sha256.BLOCK + Sha256.LENGTH);
        byte[] mac = new byte[Sha256.LENGTH];
        Sha256.write(state, mac, 0);
        engineReset();
        return mac;
    }

    @Override
    protected void engineReset() {
        System.arraycopy(innerStart, 0, state, 0, Sha256.WORDS);
        buffered = 0;
        length = Sha256.BLOCK;
    }

    /** Pads the buffered bytes of a message of {@code total} bytes and hashes the last block or two into the state. */
    private void finish(long total) {
        block[buffered++] = (byte) 0x80;
        if (buffered > LENGTH_AT) {
            Arrays.fill(block, buffered, Sha256.BLOCK, (byte) 0);
            sha.compress(state, block, 0);
            buffered = 0;
        }
        Arrays.fill(block, buffered, LENGTH_AT, (byte) 0);
        long bits = total * Byte.SIZE;
        for (int i = 0; i < Long.BYTES; i++) {
            block[LENGTH_AT + i] = (byte) (bits >>> (Byte.SIZE * (Long.BYTES - 1 - i)));
        }
        sha.compress(state, block, 0);
        buffered = 0;
    }

    /** The state after one block of {@code key ^ pad} (the key zero-filled to a block). */
    private void padState(byte[] key, byte pad, int[] out) {
        byte[] b = new byte[Sha256.BLOCK];
        for (int i = 0; i < Sha256.BLOCK; i++) {
            b[i] = (byte) ((i < key.length ? key[i] : 0) ^ pad);
        }
        Sha256.initialize(out);
        sha.compress(out, b, 0);
    }

    /** SHA-256 of {@code bytes} (a key longer than a block is replaced by its digest). */
    private byte[] digest(byte[] bytes) {
        Sha256.initialize(state);
        buffered = 0;
        length = 0;
        engineUpdate(bytes, 0, bytes.length);
        finish(length);
        byte[] out = new byte[Sha256.LENGTH];
        Sha256.write(state, out, 0);
        return out;
    }
}
