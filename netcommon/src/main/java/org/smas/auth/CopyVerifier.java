package org.smas.auth;

import javax.crypto.Mac;
import org.smas.auth.ActionVerifier.Verdict;
import org.smas.protocol.ActionAuth;
import org.smas.protocol.InstructionCopy;

/**
 * The simulator's check of the coach's instruction copies under a team secret, the rules of
 * {@link ActionVerifier} with one coach in place of a robot: the MAC must verify under the key of the coach epoch
 * the copy names; then a copy of the current epoch needs a higher counter ({@link Verdict#REPLAYED} otherwise),
 * a newer epoch is a restarted coach that takes over at once ({@link Verdict#NEW_PERMIT}), an older one is
 * {@link Verdict#OLD_PERMIT}. Not thread-safe: the action socket's thread calls it.
 */
public final class CopyVerifier {
    private final TeamSecret secret;
    private final Session session;
    private long epoch;
    private long counter;
    private Mac mac;

    public CopyVerifier(TeamSecret secret) {
        this(secret, null);
    }

    /** A verifier for the simulator's {@code session}: copies signed for any other session do not verify. */
    public CopyVerifier(TeamSecret secret, Session session) {
        this.secret = secret;
        this.session = session;
    }

    public Verdict verify(InstructionCopy copy) {
        ActionAuth auth = copy.auth();
        if (auth == null) {
            return Verdict.UNSIGNED;
        }
        Mac keyed = auth.epoch() == epoch && mac != null ? mac : Hmac.keyed(CopySigner.coachKey(secret, auth.epoch(), session));
        if (!ActionSigner.macIs(keyed, copy.withAuth(null), auth.epoch(), auth.counter(), auth.mac())) {
            return Verdict.BAD_MAC;
        }
        if (auth.epoch() < epoch) {
            return Verdict.OLD_PERMIT;
        }
        if (auth.epoch() > epoch) {
            epoch = auth.epoch();
            mac = keyed;
            counter = auth.counter();
            return Verdict.NEW_PERMIT;
        }
        if (auth.counter() <= counter) {
            return Verdict.REPLAYED;
        }
        counter = auth.counter();
        return Verdict.ACCEPTED;
    }

    /** The epoch of the coach whose copies are taken, 0 before the first. */
    public long epoch() {
        return epoch;
    }
}
