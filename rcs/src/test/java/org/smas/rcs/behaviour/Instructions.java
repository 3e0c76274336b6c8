package org.smas.rcs.behaviour;

import java.util.List;

import org.smas.protocol.CoachInstruction;
import org.smas.protocol.PlayerInstruction;
import org.smas.protocol.Strategy;
import org.smas.protocol.TeamStrategy;

/** Coach instructions as the coach would send them. */
final class Instructions {
    private Instructions() {
    }

    static CoachInstruction player(int id, int strategy, int object) {
        return new CoachInstruction(1, -1, null, List.of(new PlayerInstruction(id, strategy, object)));
    }

    static CoachInstruction pass(int passer, int receiver) {
        return new CoachInstruction(1, -1, new TeamStrategy(Strategy.TEAM_ASSIST, receiver),
                List.of(new PlayerInstruction(passer, Strategy.PASS, receiver),
                        new PlayerInstruction(receiver, Strategy.CATCH_PASS, passer)));
    }

    static CoachInstruction team(int strategy, int object) {
        return new CoachInstruction(1, -1, new TeamStrategy(strategy, object), List.of());
    }
}
