package org.smas.auth;

import javax.crypto.Mac;
import org.smas.protocol.ActionAuth;
import org.smas.protocol.FrameAuth;
import org.smas.protocol.ProtocolCodec;
import org.smas.protocol.VisionFrame;
import org.smas.protocol.VisionSubscription;

/**
 * A subscriber's side of the simulator's sessions under a team secret: takes a frame only when its {@code FA}
 * verifies, follows the latest session (a restarted simulator's first frame switches at once; frames of an earlier
 * session are refused from then on), refuses a frame not newer than the last one taken in the session, and signs
 * the subscriber's subscriptions for the current session. Thread-safe.
 */
public final class SessionFollower {
    private static final ProtocolCodec CODEC = new ProtocolCodec();

    /** What became of a frame. */
    public enum Verdict {
        /** Right MAC, current session, a newer frame. */
        ACCEPTED,
        /** Right MAC under a session that started later than the current one: the simulator was restarted. */
        NEW_SESSION,
        /** No {@code FA} piece. */
        UNSIGNED,
        /** A MAC that does not verify: forged, altered, or under another secret. */
        BAD_MAC,
        /** A genuine frame of a session older than the current one (a replay from before a restart). */
        OLD_SESSION,
        /** A frame number not above the last one taken in this session: a replay or a duplicate. */
        REPLAYED;

        public boolean accepted() {
            return this == ACCEPTED || this == NEW_SESSION;
        }
    }

    private final TeamSecret secret;
    private Session session;
    private Mac mac;
    private long lastTag = -1;
    private long counter;

    public SessionFollower(TeamSecret secret) {
        this.secret = secret;
    }

    /** Checks a frame, its MAC over the frame encoded again (a frame whose bytes are not at hand). */
    public Verdict verify(VisionFrame f) {
        return verify(f, null, 0);
    }

    /**
     * Checks a frame as it arrived: {@code text[0, length)} are the datagram's bytes, whose part before the
     * {@code FA} piece is what the simulator signed, so the MAC is checked over them with no encoding; only when
     * they do not verify (or are {@code null}) is the frame's canonical text tried too, so that a frame written
     * otherwise (other white space or number spellings) verifies as before.
     */
    public synchronized Verdict verify(VisionFrame f, byte[] text, int length) {
        FrameAuth a = f.auth();
        if (a == null) {
            return Verdict.UNSIGNED;
        }
        boolean current = session != null && a.session() == session.start() && a.nonce().equals(session.nonce());
        Session named = current ? session : Session.of(a);
        Mac keyed = current ? mac : Hmac.keyed(named.frameKey(secret));
        if (!macVerifies(keyed, f, text, length)) {
            return Verdict.BAD_MAC;
        }
        if (!current) {
            if (!named.laterThan(session)) {
                return Verdict.OLD_SESSION;
            }
            session = named;
            mac = keyed;
            lastTag = f.tag();
            return Verdict.NEW_SESSION;
        }
        if (f.tag() <= lastTag) {
            return Verdict.REPLAYED;
        }
        lastTag = f.tag();
        return Verdict.ACCEPTED;
    }

    private static boolean macVerifies(Mac keyed, VisionFrame f, byte[] text, int length) {
        String given = f.auth().mac();
        int signed = text == null ? -1 : SignedFrameText.signedLength(text, length);
        if (signed >= 0 && SessionSigner.frameMacIs(keyed, text, signed, given)) {
            return true;
        }
        byte[] canonical = CODEC.encodeBytes(f.withAuth(null));
        return SessionSigner.frameMacIs(keyed, canonical, canonical.length, given);
    }

    /** The session followed, or {@code null} before the first genuine frame. */
    public synchronized Session session() {
        return session;
    }

    /** The subscription signed for the current session (unchanged before the first genuine frame). */
    public synchronized VisionSubscription sign(VisionSubscription s) {
        if (session == null) {
            return s;
        }
        VisionSubscription plain = s.withAuth(null);
        long c = ++counter;
        return plain.withAuth(new ActionAuth(session.start(), c,
                ActionSigner.compute(mac, plain, session.start(), c)));
    }
}
