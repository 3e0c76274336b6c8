package org.smas.auth;

/**
 * The SHA-256 compression function (FIPS 180-4, section 6.2.2) on a state of eight words, for {@link KeyedSha256}.
 *
 * <p>Written here rather than used through {@code java.security.MessageDigest} because of where it runs: the
 * processes of a local match run C1 code alone ({@code -XX:TieredStopAtLevel=1}), where the JDK's SHA-256 has no CPU
 * instructions either, and an HMAC that starts from a kept state needs a copy of a JDK digest for every MAC: a native
 * {@code clone} and about 1 KB of garbage each time. Here a state is eight ints that the caller copies, and a
 * compression allocates nothing. The digests are the JDK's, byte for byte ({@code KeyedSha256Test}).
 */
final class Sha256 {
    /** Bytes in a block. */
    static final int BLOCK = 64;
    /** Bytes in a digest. */
    static final int LENGTH = 32;
    /** Words in a state. */
    static final int WORDS = 8;
    /** The initial state H(0): the first 32 bits of the fractional parts of the square roots of the first 8 primes. */
    private static final int[] INITIAL = {
        0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a, 0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19 };
    /** The round constants: the first 32 bits of the fractional parts of the cube roots of the first 64 primes. */
    private static final int[] K = {
        0x428a2f98, 0x71374491, 0xb5c0fbcf, 0xe9b5dba5, 0x3956c25b, 0x59f111f1, 0x923f82a4, 0xab1c5ed5,
        0xd807aa98, 0x12835b01, 0x243185be, 0x550c7dc3, 0x72be5d74, 0x80deb1fe, 0x9bdc06a7, 0xc19bf174,
        0xe49b69c1, 0xefbe4786, 0x0fc19dc6, 0x240ca1cc, 0x2de92c6f, 0x4a7484aa, 0x5cb0a9dc, 0x76f988da,
        0x983e5152, 0xa831c66d, 0xb00327c8, 0xbf597fc7, 0xc6e00bf3, 0xd5a79147, 0x06ca6351, 0x14292967,
        0x27b70a85, 0x2e1b2138, 0x4d2c6dfc, 0x53380d13, 0x650a7354, 0x766a0abb, 0x81c2c92e, 0x92722c85,
        0xa2bfe8a1, 0xa81a664b, 0xc24b8b70, 0xc76c51a3, 0xd192e819, 0xd6990624, 0xf40e3585, 0x106aa070,
        0x19a4c116, 0x1e376c08, 0x2748774c, 0x34b0bcb5, 0x391c0cb3, 0x4ed8aa4a, 0x5b9cca4f, 0x682e6ff3,
        0x748f82ee, 0x78a5636f, 0x84c87814, 0x8cc70208, 0x90befffa, 0xa4506ceb, 0xbef9a3f7, 0xc67178f2 };

    /** The message schedule, kept to allocate nothing per block. */
    private final int[] w = new int[64];

    /** Sets {@code state} to H(0). */
    static void initialize(int[] state) {
        System.arraycopy(INITIAL, 0, state, 0, WORDS);
    }

    /** Hashes the block of {@value #BLOCK} bytes at {@code block[offset]} into {@code state}. */
    void compress(int[] state, byte[] block, int offset) {
        int[] w = this.w;
        for (int t = 0, i = offset; t < 16; t++, i += 4) {
            w[t] = (block[i] << 24) | ((block[i + 1] & 0xff) << 16) | ((block[i + 2] & 0xff) << 8)
                    | (block[i + 3] & 0xff);
        }
        for (int t = 16; t < 64; t++) {
            int x = w[t - 2];
            int y = w[t - 15];
            w[t] = (Integer.rotateRight(x, 17) ^ Integer.rotateRight(x, 19) ^ (x >>> 10)) + w[t - 7]
                    + (Integer.rotateRight(y, 7) ^ Integer.rotateRight(y, 18) ^ (y >>> 3)) + w[t - 16];
        }
        int a = state[0];
        int b = state[1];
        int c = state[2];
        int d = state[3];
        int e = state[4];
        int f = state[5];
        int g = state[6];
        int h = state[7];
        for (int t = 0; t < 64; t++) {
            int t1 = h + sigma1(e) + choose(e, f, g) + K[t] + w[t];
            int t2 = sigma0(a) + majority(a, b, c);
            h = g;
            g = f;
            f = e;
            e = d + t1;
            d = c;
            c = b;
            b = a;
            a = t1 + t2;
        }
        state[0] += a;
        state[1] += b;
        state[2] += c;
        state[3] += d;
        state[4] += e;
        state[5] += f;
        state[6] += g;
        state[7] += h;
    }

    /** Writes {@code state} big-endian into {@code out} from {@code offset} ({@value #LENGTH} bytes). */
    static void write(int[] state, byte[] out, int offset) {
        for (int i = 0; i < WORDS; i++) {
            int v = state[i];
            out[offset + 4 * i] = (byte) (v >>> 24);
            out[offset + 4 * i + 1] = (byte) (v >>> 16);
            out[offset + 4 * i + 2] = (byte) (v >>> 8);
            out[offset + 4 * i + 3] = (byte) v;
        }
    }

    private static int sigma0(int a) {
        return Integer.rotateRight(a, 2) ^ Integer.rotateRight(a, 13) ^ Integer.rotateRight(a, 22);
    }

    private static int sigma1(int e) {
        return Integer.rotateRight(e, 6) ^ Integer.rotateRight(e, 11) ^ Integer.rotateRight(e, 25);
    }

    private static int choose(int e, int f, int g) {
        return (e & f) ^ (~e & g);
    }

    private static int majority(int a, int b, int c) {
        return (a & b) ^ (a & c) ^ (b & c);
    }
}
