package org.smas.protocol;

/**
 * The authentication of a vision frame (extension piece {@code FA session nonce mac}, only with a team secret;
 * see docs/SECURITY.md, "Authenticated frames"): the simulator session that sent it and a truncated MAC over the
 * frame's canonical text without this piece, under that session's frame key.
 *
 * @param session the session's start, the simulator's wall clock in ms when it started (≥ 1); a restarted
 *                simulator has a later one
 * @param nonce   the session's 16 random bytes as 32 lower-case hex digits
 * @param mac     lower-case hex, 8–64 characters
 */
public record FrameAuth(long session, String nonce, String mac) {
    public FrameAuth {
        if (session < 1) {
            throw new IllegalArgumentException("session must be positive: " + session);
        }
        if (!ActionAuth.isHex(nonce, 32, 32)) {
            throw new IllegalArgumentException("nonce must be 32 lower-case hex digits: " + nonce);
        }
        if (!ActionAuth.isHex(mac, 8, 64)) {
            throw new IllegalArgumentException("mac must be 8-64 lower-case hex digits: " + mac);
        }
    }
}
