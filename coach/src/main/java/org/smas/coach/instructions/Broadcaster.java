package org.smas.coach.instructions;

import java.util.concurrent.atomic.AtomicLongArray;
import java.util.concurrent.atomic.AtomicReferenceArray;
import org.smas.protocol.Message;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.Side;
import org.smas.transport.TcpConnection;
import org.smas.transport.fault.FaultInjector;

/**
 * The instruction channels to the permitted robots (the design's "broadcaster"): one TCP connection per
 * robot id. Sending never blocks the decision thread: the transport's bounded outbound queue takes the
 * message or refuses it, and a refused message is counted as dropped (the next instruction or refresh
 * carries the current state anyway).
 */
public final class Broadcaster {

    private final int firstId;
    private final AtomicReferenceArray<TcpConnection> channels = new AtomicReferenceArray<>(ObjectIds.TEAM_SIZE);
    private final AtomicLongArray sent = new AtomicLongArray(ObjectIds.TEAM_SIZE);
    private final AtomicLongArray dropped = new AtomicLongArray(ObjectIds.TEAM_SIZE);
    private final AtomicLongArray lastSeen = new AtomicLongArray(ObjectIds.TEAM_SIZE);

    private volatile FaultInjector faults;

    public Broadcaster(Side side) {
        this.firstId = ObjectIds.firstId(side);
    }

    /**
     * Instructions go through this fault layer from now on ({@code --faults}): TCP loses no bytes, so a lost
     * instruction is dropped before it is written and a delayed one is written later, in order unless reordered.
     */
    public void injectFaults(FaultInjector f) {
        this.faults = f;
    }

    /** Robot {@code robotId} now listens on {@code connection}. */
    public void attach(int robotId, TcpConnection connection, long nowMillis) {
        int s = slot(robotId);
        channels.set(s, connection);
        lastSeen.set(s, nowMillis);
    }

    /** The connection of robot {@code robotId} went away (no effect when a newer one replaced it). */
    public void detach(int robotId, TcpConnection connection) {
        channels.compareAndSet(slot(robotId), connection, null);
    }

    /** Something arrived from robot {@code robotId}. */
    public void touch(int robotId, long nowMillis) {
        lastSeen.set(slot(robotId), nowMillis);
    }

    /** Sends {@code m} to every attached robot. */
    public void broadcast(Message m) {
        for (int s = 0; s < ObjectIds.TEAM_SIZE; s++) {
            TcpConnection c = channels.get(s);
            if (c != null) {
                FaultInjector f = faults;
                if (f != null) {
                    if (c.isOpen()) {
                        f.submit(() -> c.send(m));
                        sent.incrementAndGet(s);
                    } else {
                        dropped.incrementAndGet(s);
                    }
                } else if (c.send(m)) {
                    sent.incrementAndGet(s);
                } else {
                    dropped.incrementAndGet(s);
                }
            }
        }
    }

    public boolean attached(int robotId) {
        return channels.get(slot(robotId)) != null;
    }

    public long sent(int robotId) {
        return sent.get(slot(robotId));
    }

    public long dropped(int robotId) {
        return dropped.get(slot(robotId));
    }

    public long lastSeenMillis(int robotId) {
        return lastSeen.get(slot(robotId));
    }

    public long totalSent() {
        long t = 0;
        for (int s = 0; s < ObjectIds.TEAM_SIZE; s++) {
            t += sent.get(s);
        }
        return t;
    }

    public long totalDropped() {
        long t = 0;
        for (int s = 0; s < ObjectIds.TEAM_SIZE; s++) {
            t += dropped.get(s);
        }
        return t;
    }

    private int slot(int robotId) {
        int s = robotId - firstId;
        if (s < 0 || s >= ObjectIds.TEAM_SIZE) {
            throw new IllegalArgumentException("robot " + robotId + " is not on this team");
        }
        return s;
    }
}
