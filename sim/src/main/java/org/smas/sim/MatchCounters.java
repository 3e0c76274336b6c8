package org.smas.sim;

/**
 * What the match thread counts as it plays: frames sent, remote robots' late or missing answers, lockstep
 * waits that timed out and real-time ticks given up. Written on the match thread only; read after the end.
 */
public final class MatchCounters {
    private long framesSent;
    private long lateOrMissing;
    private long lockstepTimeouts;
    private long realtimeOverruns;

    void frameSent() {
        framesSent++;
    }

    void lateOrMissingAnswer() {
        lateOrMissing++;
    }

    void lockstepTimedOut() {
        lockstepTimeouts++;
    }

    void realtimeOverran() {
        realtimeOverruns++;
    }

    public long framesSent() {
        return framesSent;
    }

    public long lateOrMissing() {
        return lateOrMissing;
    }

    public long lockstepTimeouts() {
        return lockstepTimeouts;
    }

    public long realtimeOverruns() {
        return realtimeOverruns;
    }
}
