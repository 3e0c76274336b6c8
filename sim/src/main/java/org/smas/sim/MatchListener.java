package org.smas.sim;

import org.smas.protocol.GameState;
import org.smas.sim.play.Goal;

/**
 * Hears a running match. Called on the match thread: keep it short (hand work over to another thread, e.g.
 * {@code SwingUtilities.invokeLater}), do not block, do not call back into the engine's commands from here
 * expecting them to take effect within the same tick.
 */
public interface MatchListener {
    /** After every tick (and while waiting or paused, at the frame rate). */
    void afterTick(WorldSnapshot snapshot);

    /** A goal was scored in the tick just played. */
    default void onGoal(Goal goal, WorldSnapshot snapshot) {
    }

    /** The game state changed. */
    default void onStateChange(GameState from, GameState to) {
    }
}
