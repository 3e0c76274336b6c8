package org.smas.ui;

import java.util.Optional;
import org.smas.sim.MatchWindow;
import org.smas.sim.SimMain;
import org.smas.ui.panel.ControlPanel;
import picocli.CommandLine;

/**
 * {@code smas sim} with its control panel: the headless simulator's own command ({@link SimMain}, same options
 * and help), handed the panel. Without a display it says why and runs headless.
 */
public final class SimApp {
    private SimApp() {
    }

    public static void main(String[] args) {
        System.exit(new CommandLine(new SimMain(SimApp::panel)).execute(args));
    }

    /** The control panel, or empty (with the reason on stderr) when no window can open. */
    static Optional<MatchWindow> panel() {
        String problem = Display.problem();
        if (problem != null) {
            System.err.println("smas sim: no control panel: " + problem + "; running headless");
            return Optional.empty();
        }
        return Optional.of(new ControlPanel());
    }
}
