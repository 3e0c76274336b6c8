package org.smas.sim.net;

import java.net.InetSocketAddress;
import java.util.EnumMap;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.concurrent.atomic.LongAdder;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;
import org.smas.auth.ActionVerifier;
import org.smas.auth.ActionVerifier.Verdict;
import org.smas.auth.Session;
import org.smas.auth.TeamSecret;
import org.smas.protocol.CodedAction;
import org.smas.protocol.Message;
import org.smas.protocol.RobotAction;
import org.smas.transport.DropLog;
import org.smas.transport.MessageHandler;

/**
 * The action port's gate under a team secret: passes on to the {@link ActionIntake} only the actions whose
 * {@code AU} piece verifies under the robot's current (or a newer) permit with a fresh counter; every other
 * action is refused, counted by cause and logged at most once per sender every 10 s. The address-based
 * {@link ControlGuard} is not used with a secret: the key decides, wherever the action comes from, so a robot's
 * restarted holder with a new permit takes over at once. Runs on the action socket's thread.
 */
public final class AuthenticatedIntake implements MessageHandler {
    private static final Logger LOG = LoggerFactory.getLogger(AuthenticatedIntake.class);
    private static final long LOG_INTERVAL_NANOS = 10_000_000_000L;

    private final MessageHandler next;
    private final ActionVerifier verifier;
    private final Map<Verdict, LongAdder> counts = new EnumMap<>(Verdict.class);
    private final DropLog dropLog = new DropLog(LOG, LOG_INTERVAL_NANOS);

    public AuthenticatedIntake(MessageHandler next, TeamSecret secret) {
        this(next, secret, null);
    }

    /**
     * A gate for the simulator's {@code session}: the action keys are those of this session, so an action signed
     * for an earlier run of the simulator (a replay from before a restart) does not verify ({@code bad_mac}).
     */
    public AuthenticatedIntake(MessageHandler next, TeamSecret secret, Session session) {
        this.next = next;
        this.verifier = new ActionVerifier(secret, session);
        for (Verdict v : Verdict.values()) {
            counts.put(v, new LongAdder());
        }
    }

    @Override
    public void onMessage(Message m, InetSocketAddress sender) {
        if (!(m instanceof RobotAction) && !(m instanceof CodedAction)) {
            next.onMessage(m, sender);
            return;
        }
        Verdict v;
        synchronized (verifier) {
            v = verifier.verify(m);
        }
        counts.get(v).increment();
        int robot = m instanceof RobotAction a ? a.robotId() : ((CodedAction) m).robotId();
        if (v == Verdict.NEW_PERMIT) {
            LOG.info("robot {} is now commanded under permit epoch {} (from {})", robot, verifier.epochOf(robot),
                    sender);
        }
        if (v.accepted()) {
            next.onMessage(m, sender);
            return;
        }
        dropLog.warn(sender, "refused action", () -> "robot " + robot + ": " + reason(v));
    }

    private static String reason(Verdict v) {
        return switch (v) {
            case UNSIGNED -> "not signed (no AU piece; this simulator requires the team secret)";
            case OLD_PERMIT -> "signed under an older permit than the robot's current one";
            case BAD_MAC -> "bad MAC (forged, altered, signed with another robot's key or for another session)";
            case REPLAYED -> "counter not above the last one taken (a replay)";
            default -> v.name();
        };
    }

    /** Actions with this verdict so far. */
    public long count(Verdict v) {
        return counts.get(v).sum();
    }

    /** Refused actions, all causes. */
    public long refused() {
        long n = 0;
        for (Verdict v : Verdict.values()) {
            if (!v.accepted()) {
                n += count(v);
            }
        }
        return n;
    }

    /** The counters for the summary: accepted, new_permit, unsigned, old_permit, bad_mac, replayed. */
    public Map<String, Object> counters() {
        Map<String, Object> m = new LinkedHashMap<>();
        for (Verdict v : Verdict.values()) {
            m.put(v.name().toLowerCase(), count(v));
        }
        return m;
    }
}
