package org.smas.auth;

import javax.crypto.Mac;
import org.smas.protocol.ActionAuth;
import org.smas.protocol.CodedAction;
import org.smas.protocol.Message;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.RobotAction;

/**
 * The simulator's check of signed actions under a team secret. For every robot it knows the newest permit epoch
 * whose action verified and the highest counter taken under it. An action is taken when its MAC is right under
 * the key of {@code (robot, epoch)} and either its epoch is that newest one with a higher counter, or a newer
 * epoch (a new permit: the robot's new holder takes over at once, the old permit's actions are refused from then
 * on). The MAC is checked first, under the key of the epoch the action names, so a forgery counts as
 * {@link Verdict#BAD_MAC} whatever epoch it names. Not thread-safe: one action socket thread calls it.
 */
public final class ActionVerifier {
    private static final int SLOTS = ObjectIds.EAST_LAST + 1;

    /** What became of an action. */
    public enum Verdict {
        /** Right MAC, current permit, fresh counter. */
        ACCEPTED,
        /** Right MAC under a newer permit than the robot's current one: the robot changes hands. */
        NEW_PERMIT,
        /** No {@code AU} piece. */
        UNSIGNED,
        /** A permit older than the robot's current one. */
        OLD_PERMIT,
        /** A MAC that does not verify: forged, altered, or signed with another robot's key. */
        BAD_MAC,
        /** A counter not above the highest taken under this permit: a replay. */
        REPLAYED;

        public boolean accepted() {
            return this == ACCEPTED || this == NEW_PERMIT;
        }
    }

    private final TeamSecret secret;
    private final Session session;
    private final long[] epoch = new long[SLOTS];
    private final long[] counter = new long[SLOTS];
    private final Mac[] mac = new Mac[SLOTS];

    /** A verifier for a simulator without a session (keys of {@link PermitAuth#actionKey} with none). */
    public ActionVerifier(TeamSecret secret) {
        this(secret, null);
    }

    /** A verifier for the simulator's {@code session}: actions signed for any other session do not verify. */
    public ActionVerifier(TeamSecret secret, Session session) {
        this.secret = secret;
        this.session = session;
    }

    /** Checks a {@link RobotAction} or {@link CodedAction}; any other message is {@link Verdict#UNSIGNED}. */
    public Verdict verify(Message m) {
        int robot;
        ActionAuth auth;
        Message plain;
        if (m instanceof RobotAction a) {
            robot = a.robotId();
            auth = a.auth();
            plain = auth == null ? a : a.withAuth(null);
        } else if (m instanceof CodedAction c) {
            robot = c.robotId();
            auth = c.auth();
            plain = auth == null ? c : c.withAuth(null);
        } else {
            return Verdict.UNSIGNED;
        }
        if (auth == null || robot < 0 || robot >= SLOTS) {
            return Verdict.UNSIGNED;
        }
        long current = epoch[robot];
        boolean newer = auth.epoch() > current;
        // the MAC first, under the key of the epoch the action names: a forgery is a forgery whatever its epoch
        Mac keyed = auth.epoch() == current ? mac[robot]
                : Hmac.keyed(PermitAuth.actionKey(secret, robot, auth.epoch(), session));
        if (!ActionSigner.macIs(keyed, plain, auth.epoch(), auth.counter(), auth.mac())) {
            return Verdict.BAD_MAC;
        }
        if (auth.epoch() < current) {
            return Verdict.OLD_PERMIT;
        }
        if (newer) {
            epoch[robot] = auth.epoch();
            mac[robot] = keyed;
            counter[robot] = auth.counter();
            return Verdict.NEW_PERMIT;
        }
        if (auth.counter() <= counter[robot]) {
            return Verdict.REPLAYED;
        }
        counter[robot] = auth.counter();
        return Verdict.ACCEPTED;
    }

    /** The robot's current permit epoch, 0 before its first verified action. */
    public long epochOf(int robotId) {
        return epoch[robotId];
    }
}
