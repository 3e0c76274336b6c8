package org.smas.sim;

/**
 * What the match thread counts as it plays: frames sent, remote robots' late or missing answers, lockstep
 * waits that timed out and real-time ticks given up. Written by the thread playing the tick (the match thread, or
 * in lockstep the last answer's: one at a time, under {@link AnswerDrivenTicks}' lock); read after the end.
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
