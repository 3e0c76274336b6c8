package org.smas.ui.panel;

import java.awt.event.ActionEvent;
import java.awt.event.KeyEvent;
import javax.swing.AbstractAction;
import javax.swing.Action;
import javax.swing.KeyStroke;
import org.smas.protocol.GameState;

/**
 * The panel's commands as Swing actions (shared by the buttons, the menu and the keyboard): Coach, Start,
 * Pause/Resume, End. They only send commands; {@link #refresh} sets what is enabled from the current state.
 */
final class MatchControls {
    /** What the commands do (the panel wires them to the engine and the coach). */
    interface Commands {
        void startCoach();

        void start();

        void pauseOrResume();

        void end();
    }

    final Action coach;
    final Action start;
    final Action pause;
    final Action end;
    private String startHint = "";

    MatchControls(Commands c) {
        coach = action("Coach", KeyEvent.VK_C, "Start the coaching system in this process", c::startCoach);
        start = action("Start", KeyEvent.VK_S, "Start the match", c::start);
        pause = action("Pause", KeyEvent.VK_P, "Pause or resume the match", c::pauseOrResume);
        end = action("End", KeyEvent.VK_E, "End the match now", c::end);
    }

    private static Action action(String name, int key, String tip, Runnable run) {
        Action a = new AbstractAction(name) {
            @Override
            public void actionPerformed(ActionEvent e) {
                if (isEnabled()) {
                    run.run();
                }
            }
        };
        a.putValue(Action.MNEMONIC_KEY, key);
        a.putValue(Action.ACCELERATOR_KEY, KeyStroke.getKeyStroke(key, 0));
        a.putValue(Action.SHORT_DESCRIPTION, tip + " (" + KeyEvent.getKeyText(key) + ")");
        a.putValue(Action.ACTION_COMMAND_KEY, name);
        return a;
    }

    /** Enables what makes sense now; returns the hint for Start ({@code null} when it may be pressed). */
    String refresh(GameState game, CoachLauncher.State coachState, String coachFailure, int held, int subscribed,
                   int needed) {
        boolean coachIdle = coachState == CoachLauncher.State.IDLE || coachState == CoachLauncher.State.FAILED;
        coach.setEnabled(coachIdle && game != GameState.ENDED);
        coach.putValue(Action.NAME, switch (coachState) {
            case STARTING -> "Coach…";
            case RUNNING -> "Coach ✓";
            default -> "Coach";
        });
        String why = StartRule.whyNot(game, coachState, coachFailure, held, subscribed, needed);
        start.setEnabled(why == null);
        start.putValue(Action.SHORT_DESCRIPTION, why == null ? "Start the match (S)" : why);
        startHint = why == null ? "" : why;
        pause.setEnabled(game == GameState.RUNNING || game == GameState.PAUSED);
        pause.putValue(Action.NAME, game == GameState.PAUSED ? "Resume" : "Pause");
        end.setEnabled(game != GameState.ENDED);
        return why;
    }

    String startHint() {
        return startHint;
    }
}
