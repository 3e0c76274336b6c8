package org.smas.auth;

import org.smas.protocol.FrameAuth;

/**
 * One run of the simulator: its start (wall clock, ms) and 16 random bytes, fresh every run. Under a team secret
 * every key the simulator checks — frames, subscriptions, actions, instruction copies — is derived from the secret
 * and the session, so nothing signed for an earlier run verifies in a later one (docs/SECURITY.md, "Sessions").
 *
 * @param start the simulator's wall clock in ms when it started, ≥ 1: a later run has a later start
 * @param nonce 32 lower-case hex digits
 */
public record Session(long start, String nonce) {
    public Session {
        new FrameAuth(start, nonce, "00000000"); // the same ranges as on the wire
    }

    /** A fresh session starting now. */
    public static Session fresh() {
        return new Session(Math.max(1, System.currentTimeMillis()), Hmac.nonce());
    }

    /** The session a frame names. */
    public static Session of(FrameAuth a) {
        return new Session(a.session(), a.nonce());
    }

    /** Whether this session started after {@code other} ({@code null}: none yet). */
    public boolean laterThan(Session other) {
        return other == null || start > other.start;
    }

    /** {@code HMAC(secret, "smas-frame-key-v1", start, nonce)}: signs frames and subscriptions of this session. */
    byte[] frameKey(TeamSecret secret) {
        return Hmac.of(secret.bytes(), "smas-frame-key-v1", Long.toString(start), nonce);
    }

    @Override
    public String toString() {
        return start + "/" + nonce.substring(0, 8);
    }
}
