package org.smas.ui;

import java.util.Optional;
import org.smas.sim.replay.ReplayMain;
import org.smas.ui.panel.ReplayViewer;
import picocli.CommandLine;

/**
 * {@code smas replay} with its viewer: the headless verifier's own command ({@link ReplayMain}, same options and
 * help), whose {@code --view} opens the {@link ReplayViewer}.
 */
public final class ReplayApp {
    private ReplayApp() {
    }

    public static void main(String[] args) {
        System.exit(new CommandLine(new ReplayMain(() -> Optional.of(new ReplayViewer()))).execute(args));
    }
}
