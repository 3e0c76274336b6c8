package org.smas.sim.team;

import java.nio.file.Path;
import org.smas.protocol.ObjectIds;
import org.smas.rcs.behaviour.FuzzyRules;
import org.smas.rcs.behaviour.PlayerBrain;
import org.smas.rcs.behaviour.TeamStyle;
import org.smas.sim.play.MatchSetup;
import org.smas.sim.play.Pilot;
import org.smas.sim.play.RelayedPilot;
import org.smas.sim.play.Roster;
import org.smas.sim.play.TeamKind;

/**
 * Who pilots each robot of a match: the RCS behaviours in-process for built-in sides (SMAS style uncoached for
 * the baseline, DMOD style for the DMod-style opponent), a {@link RelayedPilot} for each remote robot.
 */
public final class TeamRoster implements Roster {
    private final MatchSetup setup;
    private final FuzzyRules rules;
    private final RelayedPilot[] relayed = new RelayedPilot[ObjectIds.EAST_LAST + 1];

    private TeamRoster(MatchSetup setup, FuzzyRules rules) {
        this.setup = setup;
        this.rules = rules;
    }

    /** A roster with the fuzzy rules of {@code fclDir}, or the bundled ones when {@code null}. */
    public static TeamRoster of(MatchSetup setup, Path fclDir) {
        FuzzyRules rules = fclDir == null ? FuzzyRules.bundled() : FuzzyRules.fromDirectory(fclDir);
        return new TeamRoster(setup, rules);
    }

    @Override
    public Pilot apply(int robotId) {
        TeamKind kind = setup.team(ObjectIds.sideOf(robotId));
        return switch (kind) {
            case REMOTE -> relayed[robotId] = new RelayedPilot(ObjectIds.sideOf(robotId).attackSign() > 0 ? 0 : Math.PI);
            case BASELINE -> new BrainPilot(new PlayerBrain(robotId, TeamStyle.SMAS, rules));
            case DMOD -> new BrainPilot(new PlayerBrain(robotId, TeamStyle.DMOD, rules));
        };
    }

    @Override
    public RelayedPilot relayed(int robotId) {
        return ObjectIds.isRobot(robotId) ? relayed[robotId] : null;
    }
}
