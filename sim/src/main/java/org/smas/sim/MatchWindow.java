package org.smas.sim;

/**
 * A window onto a match (the control panel). Implementations live apart from the model; the simulator finds
 * one by its class name {@value #PANEL_CLASS} (public, no-argument constructor) and runs headless when there
 * is none.
 */
public interface MatchWindow {
    String PANEL_CLASS = "org.smas.sim.panel.ControlPanel";

    /**
     * Opens the window on the engine (from the main thread, before the match thread starts). The window
     * drives the game with the engine's commands and reads its snapshots.
     */
    void open(MatchEngine engine, SimConfig config);

    /** Called on the main thread after the match ended; returns when the process may exit (window closed). */
    default void awaitClose() throws InterruptedException {
    }

    /** Opens the window on a whole simulator (its bound ports and traffic counters); by default on its engine. */
    default void open(Simulator simulator, SimConfig config) {
        open(simulator.engine(), config);
    }

    /** Blocks until the user closes the window (returns at once for a window that does not outlive the match). */
    default void awaitClosed() throws InterruptedException {
    }

    /** The control panel if it is on the class path. */
    static java.util.Optional<MatchWindow> find() {
        try {
            Class<?> c = Class.forName(PANEL_CLASS);
            return java.util.Optional.of((MatchWindow) c.getDeclaredConstructor().newInstance());
        } catch (ClassNotFoundException e) {
            return java.util.Optional.empty();
        } catch (ReflectiveOperationException | ClassCastException e) {
            throw new IllegalStateException("cannot open the control panel " + PANEL_CLASS + ": " + e, e);
        }
    }
}
