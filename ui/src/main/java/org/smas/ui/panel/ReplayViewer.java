package org.smas.ui.panel;

import java.lang.reflect.InvocationTargetException;
import java.nio.file.Path;
import java.util.concurrent.CountDownLatch;
import javax.swing.SwingUtilities;
import org.smas.sim.replay.RecordedMatch;
import org.smas.sim.replay.ReplaySpeed;
import org.smas.sim.replay.ReplayWindow;
import org.smas.ui.Display;

/**
 * Watches a recorded match in a window ({@code smas replay LOG --view}): the field as the control panel draws
 * it, the score, the clock and a transport bar. The window only reads the loaded log.
 */
public final class ReplayViewer implements ReplayWindow {
    private final CountDownLatch closed = new CountDownLatch(1);
    private volatile ReplayFrame frame;

    @Override
    public String displayProblem() {
        return Display.problem();
    }

    @Override
    public void showAndWait(RecordedMatch match, Path file, ReplaySpeed speed) throws InterruptedException {
        open(match, file, speed);
        closed.await();
    }

    /** Opens the window (waits until it shows when called off the Swing thread). */
    public void open(RecordedMatch match, Path file, ReplaySpeed speed) {
        if (frame != null) {
            throw new IllegalStateException("the replay window is open already");
        }
        Runnable show = () -> {
            ReplayFrame f = new ReplayFrame(match, file, speed, closed::countDown);
            frame = f;
            f.setVisible(true);
        };
        if (SwingUtilities.isEventDispatchThread()) {
            show.run();
            return;
        }
        try {
            SwingUtilities.invokeAndWait(show);
        } catch (InvocationTargetException e) {
            throw new IllegalStateException("cannot open the replay window: " + e.getCause(), e.getCause());
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted while opening the replay window", e);
        }
    }

    /** Closes the window. */
    public void close() {
        ReplayFrame f = frame;
        if (f != null) {
            SwingUtilities.invokeLater(f::dispose);
        }
    }

    public boolean isClosed() {
        return closed.getCount() == 0;
    }

    ReplayFrame frame() {
        return frame;
    }
}
