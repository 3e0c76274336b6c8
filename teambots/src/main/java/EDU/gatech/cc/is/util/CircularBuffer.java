package EDU.gatech.cc.is.util;

/**
 * A ring of the last {@code capacity} objects put into it; {@link #elements()} gives live cursors over it.
 * The receive buffer of a robot's transceiver (ring of 100 messages).
 */
public final class CircularBuffer {
    private final Object[] ring;
    /** Objects ever put; the ring holds the last {@code min(written, capacity)} of them. */
    private long written;

    public CircularBuffer(int capacity) {
        if (capacity < 1) {
            throw new IllegalArgumentException("capacity must be positive, got " + capacity);
        }
        ring = new Object[capacity];
    }

    public synchronized void put(Object o) {
        ring[(int) (written % ring.length)] = o;
        written++;
    }

    /** A new cursor starting at the oldest object still held; later arrivals show up through it. */
    public CircularBufferEnumeration elements() {
        return new CircularBufferEnumeration(this, oldest());
    }

    synchronized long written() {
        return written;
    }

    synchronized long oldest() {
        return Math.max(0, written - ring.length);
    }

    synchronized Object at(long index) {
        return ring[(int) (index % ring.length)];
    }
}
