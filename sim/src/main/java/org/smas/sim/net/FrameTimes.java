package org.smas.sim.net;

/**
 * When each recent frame was sent (monotonic nanos), by frame tag, so an action answering a frame gives the
 * response time. A ring: only the last {@link #CAPACITY} frames are known. Written by the match thread, read
 * by the transport thread.
 */
public final class FrameTimes {
    public static final int CAPACITY = 1024;

    private final long[] tags = new long[CAPACITY];
    private final long[] nanos = new long[CAPACITY];
    private volatile long latest = -1;

    public FrameTimes() {
        java.util.Arrays.fill(tags, -1);
    }

    public synchronized void sent(long tag, long nanoTime) {
        int i = (int) (tag & (CAPACITY - 1));
        tags[i] = tag;
        nanos[i] = nanoTime;
        latest = Math.max(latest, tag);
    }

    /** Tag of the newest frame sent, or −1 before the first. */
    public long latestTag() {
        return latest;
    }

    /** Send time of a frame, or −1 when it is unknown or too old. */
    public synchronized long sentAt(long tag) {
        if (tag < 0) {
            return -1;
        }
        int i = (int) (tag & (CAPACITY - 1));
        return tags[i] == tag ? nanos[i] : -1;
    }
}
