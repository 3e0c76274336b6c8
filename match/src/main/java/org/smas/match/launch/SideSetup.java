package org.smas.match.launch;

import java.util.List;
import org.smas.protocol.CoordinationMode;
import org.smas.sim.play.TeamKind;

/**
 * Who plays one side and how: the team kind and, for the coached team ({@link TeamKind#REMOTE}: a coach and
 * five RCS processes), its coordination mode and the coach's own options.
 *
 * @param mode      the coached team's coordination mode; null for a built-in team
 * @param coachArgs extra options for the coach, as on {@code smas coach}'s command line (e.g.
 *                  {@code --pass-policy design}); empty for a built-in team
 */
public record SideSetup(TeamKind kind, CoordinationMode mode, List<String> coachArgs) {

    public SideSetup {
        if (kind == null) {
            throw new IllegalArgumentException("a side needs a team");
        }
        coachArgs = List.copyOf(coachArgs);
        if (kind == TeamKind.REMOTE && mode == null) {
            throw new IllegalArgumentException("the coached team needs a coordination mode");
        }
        if (kind != TeamKind.REMOTE && (mode != null || !coachArgs.isEmpty())) {
            throw new IllegalArgumentException("coach options need the coached team, not " + kind.label());
        }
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

    /** Whether a coach and RCS processes play this side. */
    public boolean coached() {
        return kind == TeamKind.REMOTE;
    }

    public String label() {
        return kind.label();
    }

    /** The coached team in {@code m} (a built-in team has no mode to set). */
    public SideSetup withMode(CoordinationMode m) {
        return coached() ? new SideSetup(kind, m, coachArgs) : this;
    }

    public SideSetup withCoachArgs(List<String> args) {
        return new SideSetup(kind, mode, args);
    }
}
