package org.smas.sim.net;

/**
 * When each recent frame was sent (monotonic nanos), by frame tag, so an action answering a frame gives the
 * response time, and whether it was a frame of the game in play: only those count in the match's response times
 * (before the kick-off the processes are still starting, and a paused game is not play). A ring: only the last
 * {@link #CAPACITY} frames are known. Written by the match thread, read by the transport thread.
 */
public final class FrameTimes {
    public static final int CAPACITY = 1024;

    private final long[] tags = new long[CAPACITY];
    private final long[] nanos = new long[CAPACITY];
    private final boolean[] inPlay = new boolean[CAPACITY];
    private volatile long latest = -1;

    public FrameTimes() {
        java.util.Arrays.fill(tags, -1);
    }

    /** Frame {@code tag} went out at {@code nanoTime}; {@code played}: a frame of the running game. */
    public synchronized void sent(long tag, long nanoTime, boolean played) {
        int i = (int) (tag & (CAPACITY - 1));
        tags[i] = tag;
        nanos[i] = nanoTime;
        inPlay[i] = played;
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

    /** Whether a known frame was one of the running game. */
    public synchronized boolean inPlay(long tag) {
        int i = (int) (tag & (CAPACITY - 1));
        return tag >= 0 && tags[i] == tag && inPlay[i];
    }
}
