package org.smas.auth;

import java.nio.charset.StandardCharsets;
import javax.crypto.Mac;
import org.smas.protocol.ActionAuth;
import org.smas.protocol.FrameAuth;
import org.smas.protocol.ProtocolCodec;
import org.smas.protocol.VisionFrame;
import org.smas.protocol.VisionSubscription;

/**
 * The simulator's side of its session under a team secret: signs every vision frame ({@code FA session nonce mac}
 * with {@code mac = HMAC(frameKey, frame text)}, the frame's canonical text without {@code FA}, length-prefixed)
 * and checks the subscriptions' {@code AU} pieces. One MAC per frame, whatever the number of subscribers: the
 * signed bytes go to all of them. Thread-safe.
 */
public final class SessionSigner {
    private static final ProtocolCodec CODEC = new ProtocolCodec();

    private final Session session;
    private final Mac mac;
    private final byte[] suffixStart;

    public SessionSigner(TeamSecret secret, Session session) {
        this.session = session;
        this.mac = Hmac.keyed(session.frameKey(secret));
        this.suffixStart = ("FA " + session.start() + " " + session.nonce() + " ").getBytes(StandardCharsets.US_ASCII);
    }

    public Session session() {
        return session;
    }

    /**
     * The signed frame's bytes: {@code plain} (a frame's canonical text without {@code FA}, as the codec writes it)
     * followed by its {@code FA} piece.
     */
    public byte[] sign(byte[] plain) {
        String m;
        synchronized (mac) {
            m = frameMac(mac, plain);
        }
        byte[] out = new byte[plain.length + suffixStart.length + m.length() + 1];
        System.arraycopy(plain, 0, out, 0, plain.length);
        System.arraycopy(suffixStart, 0, out, plain.length, suffixStart.length);
        for (int i = 0; i < m.length(); i++) {
            out[plain.length + suffixStart.length + i] = (byte) m.charAt(i);
        }
        out[out.length - 1] = ';';
        return out;
    }

    /** The frame with its {@code FA} piece (for senders that send messages rather than bytes). */
    public VisionFrame sign(VisionFrame frame) {
        VisionFrame plain = frame.withAuth(null);
        byte[] text = CODEC.encodeBytes(plain);
        synchronized (mac) {
            return plain.withAuth(new FrameAuth(session.start(), session.nonce(), frameMac(mac, text)));
        }
    }

    /**
     * Whether a subscription's {@code AU} verifies under this session's key with a counter above {@code after}
     * (the last one taken from the same subscriber).
     */
    public boolean verifies(VisionSubscription s, long after) {
        ActionAuth a = s.auth();
        if (a == null || a.epoch() != session.start() || a.counter() <= after) {
            return false;
        }
        synchronized (mac) {
            return ActionSigner.macIs(mac, s.withAuth(null), a.epoch(), a.counter(), a.mac());
        }
    }

    /** The truncated MAC of a frame text (the caller owns {@code mac}). */
    static String frameMac(Mac mac, byte[] plain) {
        return Hmac.hex(fullFrameMac(mac, plain, plain.length), ActionSigner.MAC_BYTES);
    }

    /** Whether {@code hex} is the truncated MAC of the frame text {@code text[0, length)} (the caller owns {@code mac}). */
    static boolean frameMacIs(Mac mac, byte[] text, int length, String hex) {
        return Hmac.sameHex(fullFrameMac(mac, text, length), ActionSigner.MAC_BYTES, hex);
    }

    private static byte[] fullFrameMac(Mac mac, byte[] text, int length) {
        Hmac.lengthPrefix(mac, length);
        mac.update(text, 0, length);
        return mac.doFinal();
    }
}
