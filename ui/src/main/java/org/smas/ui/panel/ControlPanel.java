package org.smas.ui.panel;

import java.lang.reflect.InvocationTargetException;
import java.nio.file.Path;
import java.util.concurrent.CountDownLatch;
import javax.swing.SwingUtilities;
import org.smas.coach.CoachConfig;
import org.smas.sim.MatchEngine;
import org.smas.sim.MatchWindow;
import org.smas.sim.SimConfig;
import org.smas.sim.Simulator;

/**
 * The simulator's Swing control panel (DESIGN.md §1): what {@code smas sim} opens without {@code --headless}.
 * The window reads the engine's snapshots and sends it commands; its Coach button starts the coaching system
 * in this process on {@link CoachConfig#DEFAULT_PORT} (or the port given), fed by the simulator's own vision
 * and action endpoints and holding the simulator's team secret, if it has one.
 */
public final class ControlPanel implements MatchWindow {
    private final int coachPort;
    private final CountDownLatch closed = new CountDownLatch(1);
    private volatile PanelFrame frame;

    /** The panel {@code smas sim} opens: coach on the default port. */
    public ControlPanel() {
        this(CoachConfig.DEFAULT_PORT);
    }

    /** @param coachPort TCP port of the coach the Coach button starts (0 = any free port) */
    public ControlPanel(int coachPort) {
        if (coachPort < 0 || coachPort > 65535) {
            throw new IllegalArgumentException("coach port must be 0..65535, got " + coachPort);
        }
        this.coachPort = coachPort;
    }

    @Override
    public void open(MatchEngine engine, SimConfig config) {
        open(PanelSetup.of(engine, config, coachPort));
    }

    @Override
    public void open(Simulator simulator, SimConfig config) {
        open(simulator, config, null);
    }

    /** The Coach button's coach takes the simulator's secret from {@code keyFile}; the panel shows its path. */
    @Override
    public void open(Simulator simulator, SimConfig config, Path keyFile) {
        open(PanelSetup.of(simulator, config, coachPort, keyFile));
    }

    /** Opens the window (waits until it shows when called off the Swing thread). */
    public void open(PanelSetup setup) {
        if (frame != null) {
            throw new IllegalStateException("the control panel is open already");
        }
        Runnable show = () -> {
            PanelFrame f = new PanelFrame(setup, closed::countDown);
            frame = f;
            f.setVisible(true);
        };
        if (SwingUtilities.isEventDispatchThread()) {
            show.run();
            return;
        }
        try {
            SwingUtilities.invokeAndWait(show);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted while opening the control panel", e);
        } catch (InvocationTargetException e) {
            throw new IllegalStateException("cannot open the control panel: " + e.getCause(), e.getCause());
        }
    }

    @Override
    public void awaitClosed() throws InterruptedException {
        if (frame != null) {
            closed.await();
        }
    }

    /** Closes the window (ends the match, stops the coach it started). */
    public void close() {
        PanelFrame f = frame;
        if (f != null) {
            SwingUtilities.invokeLater(f::dispose);
        }
    }

    /** Whether the window closed and released the coach. */
    public boolean isClosed() {
        return closed.getCount() == 0;
    }

    PanelFrame frame() {
        return frame;
    }
}
