package org.smas.sim.net;

import java.net.InetSocketAddress;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.concurrent.atomic.LongAdder;
import java.util.function.LongSupplier;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;
import org.smas.auth.ActionVerifier.Verdict;
import org.smas.auth.CopyVerifier;
import org.smas.auth.Session;
import org.smas.auth.TeamSecret;
import org.smas.protocol.InstructionCopy;
import org.smas.transport.DropLog;

/**
 * Who may put instruction copies on the record (docs/SECURITY.md, "Instruction copies"). With a team secret only
 * copies signed with the coach key ({@link CopyVerifier}): a forged, altered or replayed copy is refused wherever
 * it comes from, and a restarted coach (newer epoch) takes over at once. Without a secret the first source that
 * sends a copy is the coach; another source is refused until that one has been silent for the hold time (a
 * restarted coach). Refusals are counted by cause and logged with the sender at most once per sender every 10 s.
 * Runs on the action socket's thread.
 */
public final class CopyGate {
    private static final Logger LOG = LoggerFactory.getLogger(CopyGate.class);
    private static final long LOG_INTERVAL_NANOS = 10_000_000_000L;

    private final CopyVerifier verifier;
    private final long holdNanos;
    private final LongSupplier nanoClock;
    private final DropLog dropLog = new DropLog(LOG, LOG_INTERVAL_NANOS);
    private final Map<String, LongAdder> refused = new LinkedHashMap<>();
    private InetSocketAddress coach;
    private long lastFromCoach;

    /**
     * @param secret    the team secret, or {@code null}: then the coach is told by its address and port
     * @param holdMs    without a secret: silence after which another source may take over
     * @param nanoClock monotonic clock
     */
    public CopyGate(TeamSecret secret, long holdMs, LongSupplier nanoClock) {
        this(secret, null, holdMs, nanoClock);
    }

    /** As above, for the simulator's {@code session}: copies signed for another session are refused ({@code bad_mac}). */
    public CopyGate(TeamSecret secret, Session session, long holdMs, LongSupplier nanoClock) {
        this.verifier = secret == null ? null : new CopyVerifier(secret, session);
        this.holdNanos = holdMs * 1_000_000L;
        this.nanoClock = nanoClock;
        for (String cause : secret == null ? new String[] {"other_source"}
                : new String[] {"unsigned", "old_permit", "bad_mac", "replayed"}) {
            refused.put(cause, new LongAdder());
        }
    }

    /** Whether the copy is the coach's; a refusal is counted and logged. */
    public synchronized boolean admits(InstructionCopy copy, InetSocketAddress sender) {
        return verifier != null ? verified(copy, sender) : fromCoach(sender);
    }

    private boolean verified(InstructionCopy copy, InetSocketAddress sender) {
        Verdict v = verifier.verify(copy);
        if (v == Verdict.NEW_PERMIT) {
            LOG.info("instruction copies now come from the coach of epoch {} (from {})", verifier.epoch(), sender);
        }
        if (v.accepted()) {
            return true;
        }
        return refuse(v.name().toLowerCase(java.util.Locale.ROOT), sender, switch (v) {
            case UNSIGNED -> "not signed (no AU piece; this simulator requires the team secret)";
            case OLD_PERMIT -> "signed by an older coach than the current one";
            case BAD_MAC -> "bad MAC (forged, altered or under another secret)";
            default -> "counter not above the last one taken (a replay)";
        });
    }

    private boolean fromCoach(InetSocketAddress sender) {
        long now = nanoClock.getAsLong();
        if (coach == null || coach.equals(sender) || now - lastFromCoach > holdNanos) {
            if (!sender.equals(coach)) {
                LOG.info("instruction copies now come from {}", sender);
            }
            coach = sender;
            lastFromCoach = now;
            return true;
        }
        return refuse("other_source", sender, "the coach's copies come from " + coach);
    }

    private boolean refuse(String cause, InetSocketAddress sender, String why) {
        refused.get(cause).increment();
        dropLog.warn(sender, "refused instruction copy", () -> why);
        return false;
    }

    /** Refused copies by cause, for the summary. */
    public synchronized Map<String, Object> refusedCounts() {
        Map<String, Object> m = new LinkedHashMap<>();
        refused.forEach((k, v) -> m.put(k, v.sum()));
        return m;
    }
}
