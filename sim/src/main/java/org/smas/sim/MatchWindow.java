package org.smas.sim;

/**
 * A window onto a match (the control panel, in the {@code ui} module). The simulator stays headless: whoever
 * starts it with a window hands one to {@link SimMain}; the window reads the engine's snapshots and sends it
 * commands, and the engine never calls the window.
 */
public interface MatchWindow {

    /**
     * Opens the window on the engine (from the main thread, before the match thread starts). The window
     * drives the game with the engine's commands and reads its snapshots.
     */
    void open(MatchEngine engine, SimConfig config);

    /** Opens the window on a whole simulator (its bound ports and traffic counters); by default on its engine. */
    default void open(Simulator simulator, SimConfig config) {
        open(simulator.engine(), config);
    }

    /**
     * Opens the window on a whole simulator that authenticates with the team secret in {@code keyFile} ({@code null}:
     * unauthenticated), e.g. for a coach the window starts; by default as {@link #open(Simulator, SimConfig)}.
     */
    default void open(Simulator simulator, SimConfig config, java.nio.file.Path keyFile) {
        open(simulator, config);
    }

    /** Blocks until the user closes the window (returns at once for a window that does not outlive the match). */
    default void awaitClosed() throws InterruptedException {
    }
}
