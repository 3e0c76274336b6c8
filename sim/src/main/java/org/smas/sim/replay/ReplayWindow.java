package org.smas.sim.replay;

import java.nio.file.Path;

/**
 * A window that shows a recorded match ({@code smas replay LOG --view}). The implementation lives in the
 * {@code ui} module, apart from the model, and is handed to {@link ReplayMain} by the {@code ui} entry point.
 */
public interface ReplayWindow {

    /** Why no window can open here (no display), in one line, or {@code null} when one can. */
    String displayProblem();

    /** Opens the window on a loaded match and returns once the user closed it. */
    void showAndWait(RecordedMatch match, Path file, ReplaySpeed speed) throws InterruptedException;
}
