package org.smas.coach.permits;

import java.util.ArrayList;
import java.util.List;
import java.util.Objects;
import java.util.function.LongSupplier;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;
import org.smas.protocol.DeclineReason;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.PermitRequest;
import org.smas.protocol.Side;

/**
 * Hands out the five team member ids as control permits (DESIGN.md §1) and takes them back.
 * <ul>
 *   <li>A request for any id (wanted id 0) gets the lowest id that is neither held nor reserved; with none
 *       left it is declined with {@link DeclineReason#TEAM_FULL}.</li>
 *   <li>A request for a given id gets it when it is free, or when it is reserved for a reconnect from the
 *       same host; it is declined with {@link DeclineReason#ID_HELD} when a live connection holds it or the
 *       reservation belongs to another host, and with {@link DeclineReason#MALFORMED} when the id is not one
 *       of our team's.</li>
 *   <li>With a team secret configured, a request with another secret (or none) is declined with
 *       {@link DeclineReason#BAD_SECRET}.</li>
 *   <li>A second request on a connection that already holds a permit gets the same permit again.</li>
 *   <li>When a connection drops, its id stays reserved for the grace period, then it is free.</li>
 * </ul>
 * Everything is logged. Thread-safe: requests and drops come from transport threads, the decision thread
 * reads {@link #isLive(int)} on every frame without locking.
 */
public final class PermitRegistry {

    private static final Logger LOG = LoggerFactory.getLogger(PermitRegistry.class);

    /** The answer to a request. */
    sealed interface Outcome permits Granted, Declined {
    }

    /** Granted: {@code reconnect} tells an old permit was given back. */
    record Granted(int robotId, boolean reconnect) implements Outcome {
    }

    /** Declined with a {@link DeclineReason} code and a human-readable text. */
    record Declined(int reason, String text) implements Outcome {
    }

    private final Side side;
    private final int firstId;
    private final String secret;
    private final long graceMillis;
    private final LongSupplier clock;
    private final ControlPermit[] slots = new ControlPermit[ObjectIds.TEAM_SIZE];
    private volatile int liveMask;
    private long granted;
    private long declined;

    /**
     * @param secret      team secret, or {@code null} for none
     * @param graceMillis how long a dropped id stays reserved
     * @param clockMillis time source in ms (wall clock in the coach, a fake one in tests)
     */
    public PermitRegistry(Side side, String secret, long graceMillis, LongSupplier clockMillis) {
        this.side = side;
        this.firstId = ObjectIds.firstId(side);
        this.secret = secret;
        this.graceMillis = graceMillis;
        this.clock = clockMillis;
    }

    /** Answers a permit request arriving on {@code connection} from {@code host} ({@code remote} = host:port). */
    synchronized Outcome request(Object connection, String host, String remote, PermitRequest req) {
        return request(connection, host, remote, req, false);
    }

    /**
     * Answers a permit request; {@code authenticated}: the request's sender has proved it knows the team secret
     * (challenge–response at the {@link PermitDesk}), so the clear-text secret is not looked at.
     */
    synchronized Outcome request(Object connection, String host, String remote, PermitRequest req,
                                 boolean authenticated) {
        Objects.requireNonNull(connection, "connection");
        long now = clock.getAsLong();
        expire(now);
        Outcome outcome = decide(connection, host, remote, req, now, authenticated);
        if (outcome instanceof Granted g) {
            granted++;
            LOG.info("permit {}: robot {} to {}{}{}", g.reconnect() ? "given back" : "granted", g.robotId(),
                    remote, req.name() == null ? "" : " (" + req.name() + ")", " — " + held() + " of 5 held");
        } else if (outcome instanceof Declined d) {
            declined++;
            LOG.info("permit declined to {}: {}", remote, d.text());
        }
        return outcome;
    }

    /** Counts (and logs) a request the {@link PermitDesk} declined before it got here (failed authentication). */
    synchronized void declinedAtDesk(String remote, String text) {
        declined++;
        LOG.info("permit declined to {}: {}", remote, text);
    }

    private Outcome decide(Object connection, String host, String remote, PermitRequest req, long now,
                           boolean authenticated) {
        if (!authenticated && secret != null && !sameSecret(secret, req.secret())) {
            return new Declined(DeclineReason.BAD_SECRET, "wrong or missing team secret");
        }
        for (ControlPermit p : slots) {
            if (p != null && p.connection() == connection) {
                return new Granted(p.robotId(), false);
            }
        }
        int wanted = req.wantedId();
        if (wanted != 0) {
            int s = wanted - firstId;
            if (s < 0 || s >= ObjectIds.TEAM_SIZE) {
                return new Declined(DeclineReason.MALFORMED, "robot " + wanted + " is not on the "
                        + side.name().toLowerCase() + " team (" + firstId + "–" + (firstId + 4) + ")");
            }
            ControlPermit p = slots[s];
            if (p == null) {
                return grant(s, connection, host, remote, req.name(), now, false);
            }
            if (p.connected()) {
                return new Declined(DeclineReason.ID_HELD, "robot " + wanted + " is held by " + p.remoteAddress());
            }
            if (!p.host().equals(host)) {
                return new Declined(DeclineReason.ID_HELD, "robot " + wanted + " is reserved for a reconnect from "
                        + p.host() + " for " + (p.reservedUntilMillis() - now) + " ms");
            }
            return grant(s, connection, host, remote, req.name() != null ? req.name() : p.name(), now, true);
        }
        for (int s = 0; s < ObjectIds.TEAM_SIZE; s++) {
            if (slots[s] == null) {
                return grant(s, connection, host, remote, req.name(), now, false);
            }
        }
        return new Declined(DeclineReason.TEAM_FULL, "all five robots of the " + side.name().toLowerCase()
                + " team are taken");
    }

    /** Constant-time comparison, so the answer's timing tells nothing about how much of a guess was right. */
    private static boolean sameSecret(String expected, String given) {
        return given != null && java.security.MessageDigest.isEqual(
                expected.getBytes(java.nio.charset.StandardCharsets.UTF_8),
                given.getBytes(java.nio.charset.StandardCharsets.UTF_8));
    }

    private Granted grant(int s, Object connection, String host, String remote, String name, long now,
                          boolean reconnect) {
        slots[s] = new ControlPermit(firstId + s, connection, host, remote, name, now, -1);
        liveMask |= 1 << s;
        return new Granted(firstId + s, reconnect);
    }

    /**
     * The connection dropped: its permit, if any, becomes a reservation for the grace period.
     *
     * @return the robot id reserved, or −1 when the connection held no permit
     */
    synchronized int release(Object connection) {
        long now = clock.getAsLong();
        for (int s = 0; s < ObjectIds.TEAM_SIZE; s++) {
            ControlPermit p = slots[s];
            if (p != null && p.connection() == connection) {
                liveMask &= ~(1 << s);
                if (graceMillis == 0) {
                    slots[s] = null;
                    LOG.info("robot {} released by {}: id free", p.robotId(), p.remoteAddress());
                } else {
                    slots[s] = p.disconnected(now + graceMillis);
                    LOG.info("robot {} lost its connection {}: id reserved for {} ms", p.robotId(),
                            p.remoteAddress(), graceMillis);
                }
                return p.robotId();
            }
        }
        return -1;
    }

    /** Frees reservations whose grace period is over. */
    public synchronized void expire() {
        expire(clock.getAsLong());
    }

    private void expire(long now) {
        for (int s = 0; s < ObjectIds.TEAM_SIZE; s++) {
            ControlPermit p = slots[s];
            if (p != null && !p.connected() && now >= p.reservedUntilMillis()) {
                slots[s] = null;
                LOG.info("robot {}: no reconnect within {} ms, id free", p.robotId(), graceMillis);
            }
        }
    }

    /** Whether {@code robotId} has a permit on a live connection. Lock-free. */
    public boolean isLive(int robotId) {
        int s = robotId - firstId;
        return s >= 0 && s < ObjectIds.TEAM_SIZE && (liveMask & (1 << s)) != 0;
    }

    /** The robot id held by {@code connection}, or −1. */
    synchronized int robotOf(Object connection) {
        for (ControlPermit p : slots) {
            if (p != null && p.connection() == connection) {
                return p.robotId();
            }
        }
        return -1;
    }

    /** Permits on live connections. */
    public int held() {
        return Integer.bitCount(liveMask);
    }

    /** All permits and reservations, in id order. */
    public synchronized List<ControlPermit> snapshot() {
        expire(clock.getAsLong());
        List<ControlPermit> out = new ArrayList<>(ObjectIds.TEAM_SIZE);
        for (ControlPermit p : slots) {
            if (p != null) {
                out.add(p);
            }
        }
        return out;
    }

    public synchronized long granted() {
        return granted;
    }

    public synchronized long declined() {
        return declined;
    }
}
