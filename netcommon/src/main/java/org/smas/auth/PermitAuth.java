package org.smas.auth;

/**
 * The permit exchange under a team secret (docs/SECURITY.md, docs/PROTOCOL.md 3.5–3.7), the same computation on
 * both ends:
 * <ol>
 *   <li>RCS → coach {@code PQ wanted;NM name;AN rcsNonce;} (no secret in it);</li>
 *   <li>coach → RCS {@code PD 5 …;AC coachNonce;} — a fresh challenge, good for one answer on that connection;</li>
 *   <li>RCS → coach {@code PQ wanted;NM name;AN rcsNonce;AP answer;} with
 *       {@code answer = HMAC(secret, "smas-permit-v1", coachNonce, rcsNonce, wanted, name)};</li>
 *   <li>coach → RCS {@code PG …;AK epoch proof;} with
 *       {@code proof = HMAC(secret, "smas-grant-v1", coachNonce, rcsNonce, robot, epoch)}: the RCS checks it.</li>
 * </ol>
 * Both ends (and the simulator) then derive the permit's action key for the simulator's current session
 * {@code HMAC(secret, "smas-action-key-v2", robot, epoch, sessionStart, sessionNonce)}; it is never sent.
 */
public final class PermitAuth {
    /** Hex digits of a permit answer and a grant proof (128 bits). */
    public static final int PROOF_BYTES = 16;

    private PermitAuth() {
    }

    /** The RCS's answer to a challenge. */
    public static String answer(TeamSecret secret, String coachNonce, String rcsNonce, int wantedId, String name) {
        return Hmac.hex(Hmac.of(secret.bytes(), "smas-permit-v1", coachNonce, rcsNonce, Integer.toString(wantedId),
                name == null ? "" : name), PROOF_BYTES);
    }

    /** Whether {@code given} is the right answer (constant time). */
    public static boolean answerIsRight(TeamSecret secret, String coachNonce, String rcsNonce, int wantedId,
                                        String name, String given) {
        return Hmac.sameHex(answer(secret, coachNonce, rcsNonce, wantedId, name), given);
    }

    /** The coach's proof in a grant. */
    public static String grantProof(TeamSecret secret, String coachNonce, String rcsNonce, int robotId, long epoch) {
        return Hmac.hex(Hmac.of(secret.bytes(), "smas-grant-v1", coachNonce, rcsNonce, Integer.toString(robotId),
                Long.toString(epoch)), PROOF_BYTES);
    }

    /** Whether a grant's proof is right (constant time). */
    public static boolean grantIsGenuine(TeamSecret secret, String coachNonce, String rcsNonce, int robotId,
                                         long epoch, String given) {
        return Hmac.sameHex(grantProof(secret, coachNonce, rcsNonce, robotId, epoch), given);
    }

    /**
     * The action key of the permit {@code (robotId, epoch)} in the simulator's {@code session}; without a session
     * (before the first genuine frame, or a simulator of before sessions) {@code HMAC(secret, "smas-action-key-v1",
     * robot, epoch)}, which a simulator with a session never takes.
     */
    public static byte[] actionKey(TeamSecret secret, int robotId, long epoch, Session session) {
        if (session == null) {
            return Hmac.of(secret.bytes(), "smas-action-key-v1", Integer.toString(robotId), Long.toString(epoch));
        }
        return Hmac.of(secret.bytes(), "smas-action-key-v2", Integer.toString(robotId), Long.toString(epoch),
                Long.toString(session.start()), session.nonce());
    }
}
