package org.smas.ui.panel;

import org.smas.protocol.GameState;

/**
 * When the Start button may be pressed, and if not, the hint saying why: the match is waiting, and the coach
 * runs with every robot of its team holding a permit (DESIGN.md §1: start when all five are connected). When the
 * coach runs in another process (as {@code smas match} starts it) the panel sees no permits; there every robot
 * having subscribed to vision (which a robot does once it holds its permit) counts instead.
 */
final class StartRule {
    private StartRule() {
    }

    /** {@code null} when the match may start, else what the user must do first. */
    static String whyNot(GameState game, CoachLauncher.State coach, String coachFailure, int held, int subscribed,
                         int needed) {
        if (game != GameState.WAITING) {
            return game == GameState.ENDED ? "The match has ended" : "The match has started";
        }
        if (needed == 0) {
            return null; // no remote robots: nothing to wait for
        }
        if (coach != CoachLauncher.State.RUNNING && subscribed >= needed) {
            return null; // coached from another process
        }
        switch (coach) {
            case IDLE:
                return "Start the coach first (C)";
            case STARTING:
                return "The coach is starting…";
            case FAILED:
                return "The coach did not start: " + coachFailure + " — press Coach to retry";
            case CLOSED:
                return "The coach is closed";
            default:
                break;
        }
        if (held < needed) {
            return held + " of " + needed + " robots connected — start the RCS processes";
        }
        return null;
    }
}
