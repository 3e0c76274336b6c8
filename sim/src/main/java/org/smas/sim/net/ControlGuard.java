package org.smas.sim.net;

import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.time.Instant;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.concurrent.atomic.LongAdder;
import java.util.function.LongSupplier;
import java.util.function.Supplier;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;
import org.smas.protocol.ObjectIds;
import org.smas.vision.Subscriber;

/**
 * Who may command a robot: only its permit holder. The holder shows itself twice: its vision subscription
 * names the robot ({@code SUB port robotId}, from the holder's address), and its actions come from one UDP
 * source. An action is admitted when
 * <ol>
 *   <li>it comes from the address of the robot's vision subscriber — the oldest live one; a later subscriber
 *       claiming the same robot from another address is refused (counted once per claimant) until the
 *       holder stops renewing — and</li>
 *   <li>it comes from the source (address and port) that commands the robot: the first source is pinned.
 *       Another source takes over only when the pinned one has been silent for the hold time <em>and</em> the
 *       robot's subscriber subscribed anew since the pin was set — what a restarted RCS does before its first
 *       action. So neither a second process on the holder's machine nor a stranger can take over a live
 *       robot, nor one whose controller merely stalled.</li>
 * </ol>
 * A robot nobody subscribed for is guarded by the pin and the hold time alone. Refusals are counted and logged, at most once
 * per robot every few seconds, with the source. Used on the action socket's thread; thread-safe.
 */
public final class ControlGuard {
    private static final Logger LOG = LoggerFactory.getLogger(ControlGuard.class);
    private static final int SLOTS = ObjectIds.EAST_LAST + 1;
    private static final long REFRESH_NANOS = 200_000_000L;
    /** A takeover candidate may force a fresh look at the subscribers this often. */
    private static final long FORCED_REFRESH_NANOS = 20_000_000L;
    private static final long LOG_INTERVAL_NANOS = 5_000_000_000L;

    /** Why an action was refused. */
    public enum Refusal { NOT_SUBSCRIBER, HELD_BY_OTHER_SOURCE }

    private final Supplier<List<Subscriber>> subscribers;
    private final long holdNanos;
    private final long subscriberLiveMillis;
    private final LongSupplier nanoClock;
    private final InetAddress[] holderAddress = new InetAddress[SLOTS];
    private final InetSocketAddress[] pinned = new InetSocketAddress[SLOTS];
    /** When each pin was set, and the newest live subscription naming each robot (wall clock). */
    private final Instant[] pinnedSince = new Instant[SLOTS];
    private final Instant[] newestSubscription = new Instant[SLOTS];
    private final long[] pinnedLastNanos = new long[SLOTS];
    private final long[] lastLogNanos = new long[SLOTS];
    private final long[] suppressed = new long[SLOTS];
    private final Set<InetSocketAddress> refusedClaimants = new HashSet<>();
    private final LongAdder notSubscriber = new LongAdder();
    private final LongAdder heldByOther = new LongAdder();
    private final LongAdder claimsRefused = new LongAdder();
    private long refreshedNanos;
    private boolean refreshedOnce;

    /**
     * @param subscribers          the vision system's subscribers now
     * @param holdMillis           a source keeps its robot while its actions are at most this far apart
     * @param subscriberLiveMillis a subscription not renewed for this long no longer holds its robot
     * @param nanoClock            monotonic clock
     */
    public ControlGuard(Supplier<List<Subscriber>> subscribers, long holdMillis, long subscriberLiveMillis,
                        LongSupplier nanoClock) {
        if (holdMillis <= 0 || subscriberLiveMillis <= 0) {
            throw new IllegalArgumentException("hold and subscriber live times must be positive");
        }
        this.subscribers = subscribers;
        this.holdNanos = holdMillis * 1_000_000L;
        this.subscriberLiveMillis = subscriberLiveMillis;
        this.nanoClock = nanoClock;
    }

    /** True when {@code sender} may command {@code robotId} now (and then it holds the robot's pin). */
    public synchronized boolean admits(int robotId, InetSocketAddress sender) {
        if (robotId < 0 || robotId >= SLOTS || sender == null) {
            return false;
        }
        long now = nanoClock.getAsLong();
        refresh(now);
        InetAddress holder = holderAddress[robotId];
        if (holder != null && !holder.equals(sender.getAddress())) {
            refuse(robotId, sender, Refusal.NOT_SUBSCRIBER, now);
            return false;
        }
        InetSocketAddress pin = pinned[robotId];
        if (pin != null && !pin.equals(sender)) {
            if (now - pinnedLastNanos[robotId] <= holdNanos) {
                refuse(robotId, sender, Refusal.HELD_BY_OTHER_SOURCE, now);
                return false;
            }
            if (now - refreshedNanos >= FORCED_REFRESH_NANOS) {
                refreshedOnce = false; // the new source's subscription may be only milliseconds old
                refresh(now);
            }
            Instant renewed = newestSubscription[robotId];
            if (renewed != null && !renewed.isAfter(pinnedSince[robotId])) {
                refuse(robotId, sender, Refusal.HELD_BY_OTHER_SOURCE, now);
                return false;
            }
            LOG.info("robot {} is now commanded from {} (was {})", robotId, sender, pin);
        }
        if (pin == null || !pin.equals(sender)) {
            pinned[robotId] = sender;
            pinnedSince[robotId] = Instant.now();
        }
        pinnedLastNanos[robotId] = now;
        return true;
    }

    private void refresh(long now) {
        if (refreshedOnce && now - refreshedNanos < REFRESH_NANOS) {
            return;
        }
        refreshedOnce = true;
        refreshedNanos = now;
        InetAddress[] fresh = new InetAddress[SLOTS];
        Instant[] newest = new Instant[SLOTS];
        Instant liveSince = Instant.now().minusMillis(subscriberLiveMillis);
        List<Subscriber> subs = subscribers.get();
        // oldest first: the first live subscriber for a robot holds it
        for (Subscriber s : subs) {
            int id = s.robotId();
            if (!ObjectIds.isRobot(id) || s.lastSeen() == null || s.lastSeen().isBefore(liveSince)) {
                continue;
            }
            if (fresh[id] == null) {
                fresh[id] = s.address();
            }
            if (fresh[id].equals(s.address())) {
                if (newest[id] == null || s.since().isAfter(newest[id])) {
                    newest[id] = s.since();
                }
            } else if (!fresh[id].equals(s.address()) && refusedClaimants.add(s.target())) {
                claimsRefused.increment();
                LOG.warn("refused the claim on robot {} by vision subscriber {}: it is held from {}", id,
                        s.target(), fresh[id].getHostAddress());
            }
        }
        System.arraycopy(fresh, 0, holderAddress, 0, SLOTS);
        System.arraycopy(newest, 0, newestSubscription, 0, SLOTS);
    }

    private void refuse(int robotId, InetSocketAddress sender, Refusal why, long now) {
        (why == Refusal.NOT_SUBSCRIBER ? notSubscriber : heldByOther).increment();
        if (now - lastLogNanos[robotId] < LOG_INTERVAL_NANOS && lastLogNanos[robotId] != 0) {
            suppressed[robotId]++;
            return;
        }
        long more = suppressed[robotId];
        suppressed[robotId] = 0;
        lastLogNanos[robotId] = now;
        String reason = why == Refusal.NOT_SUBSCRIBER
                ? "not from the address of its permit holder " + holderAddress[robotId].getHostAddress()
                : "the robot is commanded from " + pinned[robotId];
        LOG.warn("refused action for robot {} from {}: {}{}", robotId, sender, reason,
                more > 0 ? " (" + more + " more refusals for this robot suppressed)" : "");
    }

    /** Actions refused because they did not come from the robot's subscriber address. */
    public long refusedNotSubscriber() {
        return notSubscriber.sum();
    }

    /** Actions refused because another source holds the robot. */
    public long refusedHeldByOther() {
        return heldByOther.sum();
    }

    /** Vision subscribers that claimed a robot held from another address. */
    public long claimsRefused() {
        return claimsRefused.sum();
    }
}
