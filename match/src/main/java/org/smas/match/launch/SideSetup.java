package org.smas.match.launch;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import org.smas.coach.CoachMain;
import org.smas.protocol.CoordinationMode;
import org.smas.sim.play.TeamKind;
import picocli.CommandLine;

/**
 * Who plays one side and how: the team kind and, for the coached team ({@link TeamKind#REMOTE}: a coach and
 * five RCS processes), its coordination mode and the coach's own options.
 *
 * <p>Every command writes a side the same way ({@link #parse}): {@code coached[:OPTIONS]} (or {@code remote}),
 * {@code baseline}, {@code dmod} or {@code teambots:CLASS}, the options after a colon or after spaces
 * ({@code coached:--pass-policy=design}, {@code "coached --pass-policy design"}).
 *
 * <p>A TeamBots team ({@code teambots:CLASS}, loaded from the match's team path) is, for the simulator, a
 * {@code remote} side: it is commanded from outside the simulator's own teams, and its commands are in the record.
 *
 * @param mode      the coached team's coordination mode; null for any other team
 * @param coachArgs extra options for the coach, as on {@code smas coach}'s command line (e.g.
 *                  {@code --pass-policy design}); empty for any other team
 * @param teamBots  the TeamBots team's main class; null for any other team
 */
public record SideSetup(TeamKind kind, CoordinationMode mode, List<String> coachArgs, String teamBots) {

    /** How a TeamBots side is written: {@code teambots:CLASS}. */
    public static final String TEAMBOTS = "teambots";

    public SideSetup {
        if (kind == null) {
            throw new IllegalArgumentException("a side needs a team");
        }
        coachArgs = List.copyOf(coachArgs);
        if (teamBots != null && (kind != TeamKind.REMOTE || mode != null || !coachArgs.isEmpty())) {
            throw new IllegalArgumentException("a TeamBots team takes no coach options");
        }
        if (kind == TeamKind.REMOTE && teamBots == null && mode == null) {
            throw new IllegalArgumentException("the coached team needs a coordination mode");
        }
        if (kind != TeamKind.REMOTE && (mode != null || !coachArgs.isEmpty())) {
            throw new IllegalArgumentException("coach options need the coached team, not " + kind.label());
        }
    }

    public SideSetup(TeamKind kind, CoordinationMode mode, List<String> coachArgs) {
        this(kind, mode, coachArgs, null);
    }

    /** The TeamBots team {@code className}. */
    public static SideSetup teamBots(String className) {
        if (className == null || className.isBlank() || className.chars().anyMatch(Character::isWhitespace)) {
            throw new IllegalArgumentException("a TeamBots team is teambots:CLASS, got 'teambots:"
                    + (className == null ? "" : className) + "'");
        }
        return new SideSetup(TeamKind.REMOTE, null, List.of(), className);
    }

    /** The coached team with the coach's defaults. */
    public static SideSetup coached(CoordinationMode mode, List<String> coachArgs) {
        return new SideSetup(TeamKind.REMOTE, mode, coachArgs);
    }

    /** A team that plays inside the simulator (baseline or dmod). */
    public static SideSetup builtIn(TeamKind kind) {
        return new SideSetup(kind, null, List.of());
    }

    /** {@code kind} with the defaults of its kind: the coached team synchronized, without coach options. */
    public static SideSetup of(TeamKind kind) {
        return kind == TeamKind.REMOTE ? coached(CoordinationMode.SYNCHRONIZED, List.of()) : builtIn(kind);
    }

    /** The team names a side may be given, as the user writes them. */
    public static final List<String> TEAMS = List.of("coached", "baseline", "dmod");

    /**
     * A side as written on the command line; the coached team's options are checked by the coach's own command
     * line, so an unknown option or a bad value fails here, before anything starts.
     *
     * @throws IllegalArgumentException with a one-line reason
     */
    public static SideSetup parse(String text, CoordinationMode mode) {
        Written w = Written.of(text);
        if (w.team().equals(TEAMBOTS)) {
            return teamBots(String.join(" ", w.options()));
        }
        SideSetup side = of(kindOf(w.team())).withMode(mode);
        if (!w.options().isEmpty()) {
            if (!side.coached()) {
                throw new IllegalArgumentException("team '" + w.text() + "': options need the coached team");
            }
            checkCoachArgs(w.text(), w.options());
            side = side.withCoachArgs(w.options());
        }
        return side;
    }

    /** {@code coached} (or {@code remote}) is the coached team; the uncoached teams keep their names. */
    public static TeamKind kindOf(String team) {
        return switch (team) {
            case "coached", "remote" -> TeamKind.REMOTE;
            case "baseline" -> TeamKind.BASELINE;
            case "dmod" -> TeamKind.DMOD;
            default -> throw new IllegalArgumentException("a team must be coached[:OPTIONS], baseline, dmod or "
                    + "teambots:CLASS, not '" + team + "'");
        };
    }

    /** The coach's own command line reads the words, so an unknown option or a bad value fails here. */
    public static void checkCoachArgs(String label, List<String> args) {
        if (args.isEmpty()) {
            return;
        }
        try {
            new CommandLine(new CoachMain()).parseArgs(args.toArray(String[]::new));
        } catch (CommandLine.ParameterException e) {
            throw new IllegalArgumentException("team '" + label + "': coach option: " + e.getMessage());
        }
    }

    /**
     * A side as written: the team's name, then its options after a colon or after spaces.
     *
     * @param text the whole text, trimmed
     */
    public record Written(String text, String team, List<String> options) {
        public Written {
            options = List.copyOf(options);
        }

        public static Written of(String text) {
            String s = text == null ? "" : text.trim();
            int colon = s.indexOf(':');
            int space = indexOfSpace(s);
            int cut = colon >= 0 && (space < 0 || colon < space) ? colon : space;
            String team = cut < 0 ? s : s.substring(0, cut);
            String rest = cut < 0 ? "" : s.substring(cut + 1).trim();
            List<String> words = new ArrayList<>();
            if (!rest.isEmpty()) {
                words.addAll(Arrays.asList(rest.split("\\s+")));
            }
            return new Written(s, team, words);
        }

        private static int indexOfSpace(String s) {
            for (int i = 0; i < s.length(); i++) {
                if (Character.isWhitespace(s.charAt(i))) {
                    return i;
                }
            }
            return -1;
        }
    }

    /** Whether a coach and RCS processes play this side. */
    public boolean coached() {
        return kind == TeamKind.REMOTE && teamBots == null;
    }

    /** Whether a TeamBots team plays this side. */
    public boolean isTeamBots() {
        return teamBots != null;
    }

    /** The side in reports: the team kind, or {@code teambots:CLASS}. */
    public String label() {
        return teamBots != null ? TEAMBOTS + ":" + teamBots : kind.label();
    }

    /** The coached team in {@code m} (a built-in team has no mode to set). */
    public SideSetup withMode(CoordinationMode m) {
        return coached() ? new SideSetup(kind, m, coachArgs) : this;
    }

    public SideSetup withCoachArgs(List<String> args) {
        return new SideSetup(kind, mode, args);
    }
}
