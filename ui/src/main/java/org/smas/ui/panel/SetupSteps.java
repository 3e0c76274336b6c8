package org.smas.ui.panel;

import org.smas.protocol.GameState;

/** The user's set-up order (DESIGN.md §1) as the side panel lists it, the step at hand marked. */
final class SetupSteps {
    private SetupSteps() {
    }

    /**
     * The steps as HTML (an open {@code <html>} the caller may append to and must close).
     *
     * @param coachAt        the address robots give as {@code --coach}
     * @param secretOption   what robots add for the team secret ({@code " --secret-file PATH"}, or "")
     * @param coachInProcess the panel's own coach runs
     * @param connected      robots holding a permit from the panel's coach
     * @param subscribed     robots subscribed to vision (with a permit from any coach)
     */
    static String html(GameState game, int needed, String coachAt, String secretOption, boolean coachInProcess,
                       int connected, int subscribed) {
        boolean coachDone = coachInProcess || (needed > 0 && subscribed >= needed);
        boolean robotsDone = needed == 0 || connected >= needed || subscribed >= needed;
        int at = current(game, needed, coachDone, robotsDone);
        String[] lines = {
            "Press <b>Coach</b> (C): the coaching system starts in this process",
            "Start each robot control system: <tt>smas rcs --coach " + coachAt + "</tt> (" + connected + " of "
                    + needed + " connected)" + (secretOption.isEmpty() ? ""
                    : "<br>&nbsp;&nbsp;&nbsp;&nbsp;&nbsp;&nbsp;with <tt>" + secretOption.strip() + "</tt>"),
            "Press <b>Start</b> (S) when all are connected",
            "Pause/Resume (P), End (E); the summary shows at the end",
        };
        StringBuilder sb = new StringBuilder("<html>");
        for (int i = 0; i < lines.length; i++) {
            boolean now = i + 1 == at;
            sb.append(now ? "<b>▶ " : "&nbsp;&nbsp;&nbsp;").append(i + 1).append(". ").append(lines[i])
                    .append(now ? "</b>" : "").append("<br>");
        }
        return sb.append("<br>").toString();
    }

    /** The step at hand, 1–4. */
    static int current(GameState game, int needed, boolean coachDone, boolean robotsDone) {
        if (game != GameState.WAITING) {
            return 4;
        }
        if (needed > 0 && !coachDone) {
            return 1;
        }
        return robotsDone ? 3 : 2;
    }
}
