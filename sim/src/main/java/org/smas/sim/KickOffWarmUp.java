package org.smas.sim;

/**
 * When a headless real-time match may kick off: once every subscribed remote robot has answered {@link #FRAMES}
 * waiting frames in a row, or {@link #LIMIT} waiting frames after the subscriptions were complete whatever the
 * answers. The seven JVMs of a local match have only just started when the last robot subscribes: they load
 * classes and compile their per-frame code in the next second, on the same cores, and a match kicked off at once
 * answered that second's frames 10–230 ms late, which alone was the p99 of a 1-minute match
 * (docs/ARCHITECTURE.md, "Real-time response"). A second of waiting frames warms every process up before anything
 * counts: the RCSs also play the running game on them, on brains of their own ({@code KickOffRehearsal} in rcs).
 * Lockstep waits for each answer anyway and kicks off at once, and so does a match that starts with no robot
 * subscribed ({@code --start-when 0}). Match thread only.
 */
final class KickOffWarmUp {
    /** A second of waiting frames answered by everyone. */
    static final int FRAMES = 40;
    /** Five seconds: robots that do not answer waiting frames (no permit yet, a silent brain) do not hold up the match. */
    static final int LIMIT = 200;

    private int answeredInRow;
    private int waited;

    /**
     * One more waiting frame, with the subscriptions complete, whose predecessor {@code allAnswered} or not. Returns
     * whether the match may kick off.
     */
    boolean ready(boolean allAnswered) {
        answeredInRow = allAnswered ? answeredInRow + 1 : 0;
        return answeredInRow >= FRAMES || ++waited >= LIMIT;
    }

    /** Subscriptions fell short again (a robot left before the kick-off): the warm-up starts over. */
    void restart() {
        answeredInRow = 0;
        waited = 0;
    }
}
