package org.smas.auth;

import javax.crypto.Mac;
import org.smas.protocol.ActionAuth;
import org.smas.protocol.InstructionCopy;

/**
 * Signs the coach's instruction copies under a team secret: {@code AU epoch counter mac} with the coach's epoch
 * (its start, a wall-clock ms value that a restarted coach makes larger), a counter one higher each time, and
 * {@code mac = HMAC(coachKey, canonical copy text, epoch, counter)} as for actions, with
 * {@code coachKey = HMAC(secret, "smas-coach-key-v1", epoch)}. Thread-safe.
 */
public final class CopySigner {
    private final long epoch;
    private final TeamSecret secret;
    private Session session;
    private Mac mac;
    private long counter;

    public CopySigner(TeamSecret secret, long epoch) {
        this.epoch = epoch;
        this.secret = secret;
        this.mac = Hmac.keyed(coachKey(secret, epoch, null));
    }

    /**
     * The key of the coach that started at {@code epoch} in the simulator's {@code session}: derived, never sent;
     * {@code HMAC(secret, "smas-coach-key-v2", epoch, sessionStart, sessionNonce)}, or without a session
     * {@code HMAC(secret, "smas-coach-key-v1", epoch)}.
     */
    static byte[] coachKey(TeamSecret secret, long epoch, Session session) {
        if (session == null) {
            return Hmac.of(secret.bytes(), "smas-coach-key-v1", Long.toString(epoch));
        }
        return Hmac.of(secret.bytes(), "smas-coach-key-v2", Long.toString(epoch), Long.toString(session.start()),
                session.nonce());
    }

    /** Signs from now on for {@code s} (a restarted simulator), at once; the counter goes on. */
    public synchronized void useSession(Session s) {
        if (s != null && !s.equals(session)) {
            session = s;
            mac = Hmac.keyed(coachKey(secret, epoch, s));
        }
    }

    public long epoch() {
        return epoch;
    }

    /** The copy with its {@code AU} piece. */
    public synchronized InstructionCopy sign(InstructionCopy c) {
        InstructionCopy plain = c.auth() == null ? c : c.withAuth(null);
        long n = ++counter;
        return plain.withAuth(new ActionAuth(epoch, n, ActionSigner.compute(mac, plain, epoch, n)));
    }
}
