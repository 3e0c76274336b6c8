package org.smas.coach.permits;

import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.atomic.AtomicLong;
import java.util.function.LongSupplier;
import org.smas.auth.Hmac;
import org.smas.auth.PermitAuth;
import org.smas.auth.TeamSecret;
import org.smas.protocol.GrantAuth;
import org.smas.protocol.PermitRequest;

/**
 * The coach's side of the permit challenge–response under a team secret ({@link PermitAuth}): a request without
 * an answer gets a fresh challenge, good for one answer on its connection; an answer is checked against it (and
 * the challenge is spent either way); a grant gets a new permit epoch and the coach's proof. Epochs are the wall
 * clock in ms, made strictly increasing, so a restarted coach's permits are newer than its predecessor's.
 * Thread-safe.
 */
final class PermitChallenges {

    /** What to do with a request. */
    sealed interface Step permits Challenge, Refuse, Pass {
    }

    /** Send this challenge (a decline with reason 5 and {@code AC}). */
    record Challenge(String coachNonce) implements Step {
    }

    /** Decline with {@code BAD_SECRET}: a secret in clear, a wrong, replayed or unasked-for answer. */
    record Refuse(String text) implements Step {
    }

    /** The answer is right: hand the request to the registry, then {@link #grantAuth} for the grant. */
    record Pass(String coachNonce, String rcsNonce) implements Step {
    }

    private final TeamSecret secret;
    private final LongSupplier clockMillis;
    private final Map<Object, String[]> open = new ConcurrentHashMap<>();
    private final AtomicLong lastEpoch = new AtomicLong();

    PermitChallenges(TeamSecret secret, LongSupplier clockMillis) {
        this.secret = secret;
        this.clockMillis = clockMillis;
    }

    Step check(Object connection, PermitRequest req) {
        if (req.secret() != null) {
            open.remove(connection);
            return new Refuse("the team secret is never accepted in clear: answer the challenge (AN, AP)");
        }
        if (req.nonce() == null) {
            return new Refuse("this coach requires the team secret: send a nonce (AN) and answer the challenge");
        }
        if (req.proof() == null) {
            String coachNonce = Hmac.nonce();
            open.put(connection, new String[] {coachNonce, req.nonce()});
            return new Challenge(coachNonce);
        }
        String[] c = open.remove(connection);
        if (c == null) {
            return new Refuse("an answer without a challenge on this connection (replayed?)");
        }
        if (!c[1].equals(req.nonce())
                || !PermitAuth.answerIsRight(secret, c[0], c[1], req.wantedId(), req.name(), req.proof())) {
            return new Refuse("wrong answer to the challenge");
        }
        return new Pass(c[0], c[1]);
    }

    /** A new permit epoch and the coach's proof for a grant of {@code robotId} after {@code pass}. */
    GrantAuth grantAuth(Pass pass, int robotId) {
        long now = clockMillis.getAsLong();
        long epoch = lastEpoch.updateAndGet(last -> Math.max(last + 1, now));
        return new GrantAuth(epoch, PermitAuth.grantProof(secret, pass.coachNonce(), pass.rcsNonce(), robotId, epoch));
    }

    /** The connection is gone: its open challenge, if any, too. */
    void forget(Object connection) {
        open.remove(connection);
    }
}
