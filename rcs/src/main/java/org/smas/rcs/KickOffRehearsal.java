package org.smas.rcs;

import org.smas.protocol.GameState;
import org.smas.protocol.VisionFrame;
import org.smas.rcs.behaviour.FuzzyRules;
import org.smas.rcs.behaviour.PlayerBrain;
import org.smas.rcs.behaviour.TeamStyle;

/**
 * Plays the running game on the waiting frames of a real-time match, on a brain of its own whose commands go nowhere.
 * A waiting frame is answered standing, so before the kick-off the JIT compiles only that path, and the behaviours,
 * fuzzy rules and avoidance ran interpreted in the first seconds of play: the robots answered the first second's
 * frames at a median of 1.1–1.2 ms and up to 34–39 ms (docs/ARCHITECTURE.md, "Real-time response"). The
 * simulator's kick-off warm-up waits for a second of answered waiting frames, and this uses that second. The robot's
 * own brain never sees the rehearsal's frames. Lockstep needs no rehearsal: it waits for every answer anyway. Decision
 * thread only.
 */
final class KickOffRehearsal {
    /**
     * Waiting frames in a row it rehearses at most: the five seconds the simulator's kick-off warm-up waits at most.
     * A panel's match waits for its Start as long as the user likes, and needs no more.
     */
    static final int LIMIT = 200;

    private final FuzzyRules rules;
    private PlayerBrain brain;
    private long frames;
    private int inRow;

    KickOffRehearsal(FuzzyRules rules) {
        this.rules = rules;
    }

    /** Decides {@code frame}, when it is a waiting real-time frame, as a running one for {@code robotId}. */
    void rehearse(VisionFrame frame, int robotId) {
        if (frame.state() != GameState.WAITING || frame.lockstep()) {
            inRow = 0;
            return;
        }
        if (inRow >= LIMIT) {
            return;
        }
        inRow++;
        if (brain == null || brain.robotId() != robotId) {
            brain = new PlayerBrain(robotId, TeamStyle.SMAS, rules);
        }
        brain.decide(frame.withState(GameState.RUNNING));
        frames++;
    }

    /** Frames rehearsed so far. */
    long frames() {
        return frames;
    }
}
