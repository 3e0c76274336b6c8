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
    private final Mac mac;
    private long counter;

    public CopySigner(TeamSecret secret, long epoch) {
        this.epoch = epoch;
        this.mac = Hmac.keyed(coachKey(secret, epoch));
    }

    /** The key of the coach that started at {@code epoch}: derived, never sent. */
    static byte[] coachKey(TeamSecret secret, long epoch) {
        return Hmac.of(secret.bytes(), "smas-coach-key-v1", Long.toString(epoch));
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
