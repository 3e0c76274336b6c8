package org.smas.auth;

import javax.crypto.Mac;
import org.smas.protocol.ActionAuth;
import org.smas.protocol.CodedAction;
import org.smas.protocol.Message;
import org.smas.protocol.ProtocolCodec;
import org.smas.protocol.RobotAction;

/**
 * Signs the actions of one permit: adds {@code AU epoch counter mac} with the counter one higher each time and
 * {@code mac = HMAC(actionKey, canonical action text, epoch, counter)} truncated to {@value #MAC_BYTES} bytes.
 * Thread-safe.
 */
public final class ActionSigner {
    /** Bytes of the truncated action MAC (96 bits, 24 hex digits). */
    public static final int MAC_BYTES = 12;
    private static final ProtocolCodec CODEC = new ProtocolCodec();

    private final int robotId;
    private final long epoch;
    private final TeamSecret secret;
    private Session session;
    private Mac mac;
    private long counter;

    /** A signer for the permit {@code (robotId, epoch)}, before any session is known. */
    public ActionSigner(TeamSecret secret, int robotId, long epoch) {
        this(secret, robotId, epoch, null);
    }

    /** A signer for the permit {@code (robotId, epoch)} in the simulator's {@code session}. */
    public ActionSigner(TeamSecret secret, int robotId, long epoch, Session session) {
        this.robotId = robotId;
        this.epoch = epoch;
        this.secret = secret;
        this.session = session;
        this.mac = Hmac.keyed(PermitAuth.actionKey(secret, robotId, epoch, session));
    }

    /**
     * Signs from now on for {@code s} (a restarted simulator): the key of this permit in that session, at once,
     * without asking the coach; the counter goes on.
     */
    public synchronized void useSession(Session s) {
        if (s != null && !s.equals(session)) {
            session = s;
            mac = Hmac.keyed(PermitAuth.actionKey(secret, robotId, epoch, s));
        }
    }

    /** The session signed for, or {@code null}. */
    public synchronized Session session() {
        return session;
    }

    public int robotId() {
        return robotId;
    }

    public long epoch() {
        return epoch;
    }

    /** Counter of the last action signed (0 before any). */
    public synchronized long counter() {
        return counter;
    }

    /** The action with its {@code AU} piece (an action for another robot is refused). */
    public synchronized RobotAction sign(RobotAction a) {
        check(a.robotId());
        RobotAction plain = a.auth() == null ? a : a.withAuth(null);
        long c = ++counter;
        return plain.withAuth(new ActionAuth(epoch, c, compute(mac, plain, epoch, c)));
    }

    /** The short-form action with its {@code AU} piece. */
    public synchronized CodedAction sign(CodedAction a) {
        check(a.robotId());
        CodedAction plain = a.auth() == null ? a : a.withAuth(null);
        long c = ++counter;
        return plain.withAuth(new ActionAuth(epoch, c, compute(mac, plain, epoch, c)));
    }

    private void check(int id) {
        if (id != robotId) {
            throw new IllegalArgumentException("this permit is for robot " + robotId + ", not " + id);
        }
    }

    /** The truncated MAC of an action without its {@code AU} piece (the caller owns {@code mac}). */
    static String compute(Mac mac, Message plain, long epoch, long counter) {
        return Hmac.hex(fullMac(mac, plain, epoch, counter), MAC_BYTES);
    }

    /** Whether {@code hex} is the truncated MAC of an action without its {@code AU} piece (the caller owns {@code mac}). */
    static boolean macIs(Mac mac, Message plain, long epoch, long counter, String hex) {
        return Hmac.sameHex(fullMac(mac, plain, epoch, counter), MAC_BYTES, hex);
    }

    private static byte[] fullMac(Mac mac, Message plain, long epoch, long counter) {
        byte[] text = CODEC.encodeBytes(plain);
        Hmac.lengthPrefix(mac, text.length);
        mac.update(text);
        Hmac.decimalPart(mac, epoch);
        Hmac.decimalPart(mac, counter);
        return mac.doFinal();
    }
}
