package org.smas.vision;

import java.net.InetSocketAddress;
import java.time.Duration;
import java.time.Instant;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.atomic.LongAdder;
import org.smas.auth.SessionSigner;
import org.smas.protocol.VisionSubscription;

/**
 * Who gets frames: subscribers keyed by target address and port, renewed by repeated subscriptions and
 * forgotten after a time-out without renewal. Thread-safe: subscriptions arrive on the socket thread,
 * frames go out on the simulator's.
 */
final class SubscriberTable {
    private static final class Entry {
        final InetSocketAddress target;
        final Instant since;
        volatile int robotId;
        volatile int channel;
        volatile long lastSeenNanos;
        volatile Instant lastSeen;
        /** Under a team secret: whether a subscription signed for the session made this entry, and its counter. */
        volatile boolean authenticated;
        volatile long counter;

        Entry(InetSocketAddress target, Instant since) {
            this.target = target;
            this.since = since;
        }
    }

    /** What a subscription message changed. */
    enum Change { ADDED, RENEWED, REMOVED, NOT_SUBSCRIBED, REFUSED, UNAUTHENTICATED, BAD_AUTH }

    private final ConcurrentHashMap<InetSocketAddress, Entry> entries = new ConcurrentHashMap<>();
    private final long timeoutNanos;
    private final int max;
    private volatile InetSocketAddress[] targets = new InetSocketAddress[0];
    final LongAdder subscriptions = new LongAdder();
    final LongAdder unsubscriptions = new LongAdder();
    final LongAdder expired = new LongAdder();
    final LongAdder refused = new LongAdder();
    final LongAdder unauthenticated = new LongAdder();
    final LongAdder badAuth = new LongAdder();
    private final SessionSigner sessions;

    /** @param sessions checks the subscriptions' {@code AU} under a team secret, or {@code null} */
    SubscriberTable(Duration timeout, int max, SessionSigner sessions) {
        this.timeoutNanos = timeout.toNanos();
        this.max = max;
        this.sessions = sessions;
    }

    /**
     * Applies a subscription (or unsubscription) from {@code sender}. Under a team secret one that is not signed
     * for the session (no {@code AU}, or one that does not verify or repeats a counter) counts for nothing: it gets
     * frames as a viewer (robot 0), and it can neither renew, change nor end a signed one. Such a subscription is
     * told apart ({@link Change#UNAUTHENTICATED} for an unsigned one naming a robot, {@link Change#BAD_AUTH}) only
     * when it adds a subscriber, so that each is logged once per subscriber.
     */
    Change apply(VisionSubscription s, InetSocketAddress sender) {
        InetSocketAddress target = new InetSocketAddress(sender.getAddress(), s.port());
        if (sessions == null) {
            return applyAs(s, target, s.robotId(), false);
        }
        Entry known = entries.get(target);
        if (sessions.verifies(s, known == null ? 0 : known.counter)) {
            return applyAs(s, target, s.robotId(), true);
        }
        boolean bad = s.auth() != null;
        (bad ? badAuth : unauthenticated).increment();
        if (known != null && known.authenticated) {
            return Change.NOT_SUBSCRIBED;
        }
        Change viewer = applyAs(s, target, 0, false);
        if (viewer != Change.ADDED) {
            return viewer;
        }
        return bad ? Change.BAD_AUTH : s.robotId() != 0 ? Change.UNAUTHENTICATED : viewer;
    }

    private Change applyAs(VisionSubscription s, InetSocketAddress target, int robotId, boolean signed) {
        if (!s.subscribe()) {
            unsubscriptions.increment();
            if (entries.remove(target) != null) {
                rebuild();
                return Change.REMOVED;
            }
            return Change.NOT_SUBSCRIBED;
        }
        subscriptions.increment();
        Entry e = entries.get(target);
        boolean added = false;
        if (e == null) {
            if (entries.size() >= max) {
                refused.increment();
                return Change.REFUSED;
            }
            Entry fresh = new Entry(target, Instant.now());
            e = entries.putIfAbsent(target, fresh);
            if (e == null) {
                e = fresh;
                added = true;
            }
        }
        e.robotId = robotId;
        e.channel = s.channel();
        if (signed) {
            e.authenticated = true;
            e.counter = s.auth().counter();
        }
        e.lastSeenNanos = System.nanoTime();
        e.lastSeen = Instant.now();
        if (added) {
            rebuild();
            return Change.ADDED;
        }
        return Change.RENEWED;
    }

    /** Current targets (cheap: a cached array, rebuilt only when the set changes). */
    InetSocketAddress[] targets() {
        return targets;
    }

    /** Forgets subscribers silent for longer than the time-out; returns how many. */
    int expire() {
        if (timeoutNanos == 0) {
            return 0;
        }
        long now = System.nanoTime();
        int n = 0;
        for (Entry e : entries.values()) {
            if (now - e.lastSeenNanos > timeoutNanos && entries.remove(e.target, e)) {
                n++;
            }
        }
        if (n > 0) {
            expired.add(n);
            rebuild();
        }
        return n;
    }

    List<Subscriber> snapshot() {
        List<Subscriber> out = new ArrayList<>(entries.size());
        for (Entry e : entries.values()) {
            out.add(new Subscriber(e.target.getAddress(), e.target.getPort(), e.robotId, e.channel, e.since,
                    e.lastSeen));
        }
        out.sort(Comparator.comparing(Subscriber::since));
        return out;
    }

    private synchronized void rebuild() {
        targets = entries.keySet().toArray(new InetSocketAddress[0]);
    }
}
