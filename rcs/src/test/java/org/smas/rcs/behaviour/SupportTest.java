package org.smas.rcs.behaviour;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.smas.geom.Vec2;
import org.smas.protocol.CoachInstruction;
import org.smas.protocol.PlayerInstruction;
import org.smas.protocol.Strategy;
import org.smas.protocol.SupportSpot;
import org.smas.protocol.TeamStrategy;

class SupportTest {

    private static CoachInstruction spot(int id, double x, double y) {
        return spot(id, Strategy.initialRole(id), x, y);
    }

    private static CoachInstruction spot(int id, int role, double x, double y) {
        return new CoachInstruction(1, -1, new TeamStrategy(Strategy.TEAM_ASSIST, 8),
                List.of(new PlayerInstruction(id, role, 0)), List.of(new SupportSpot(id, x, y)));
    }

    /** 8 has the ball; I (9, the center) stand far from the spot the coach gives me. */
    private static Scene play() {
        return Scene.of().ball(0.0, 0.0).robot(8, -0.07, 0, 0).robot(9, -0.4, -0.4, 0).robot(13, 0.5, -0.5, 0);
    }

    @Test
    void aSupporterRunsToItsSpotAndWaitsThereFacingTheBall() {
        PlayerBrain b = new PlayerBrain(9, TeamStyle.SMAS, FuzzyRules.bundled());
        b.instruct(spot(9, 0.4, 0.3));
        Command c = b.decide(play().frame());
        double toSpot = Math.atan2(0.3 + 0.4, 0.4 + 0.4);
        assertThat(Math.abs(org.smas.geom.Angles.normalize(c.heading() - toSpot))).isLessThan(0.3);
        assertThat(c.speed()).isGreaterThan(0.5);
        // at the spot it stops and faces the ball
        Command there = b.decide(Scene.of().ball(0.0, 0.0).robot(8, -0.07, 0, 0).robot(9, 0.4, 0.3, 0).frame());
        assertThat(there.speed()).isZero();
        assertThat(Math.abs(org.smas.geom.Angles.normalize(there.heading() - new Vec2(-0.4, -0.3).t())))
                .isLessThan(1e-9);
    }

    @Test
    void myInstructionWithoutASpotOrTheTeamStrategyNoneEndsSupport() {
        PlayerBrain told = new PlayerBrain(9, TeamStyle.SMAS, FuzzyRules.bundled());
        PlayerBrain untold = new PlayerBrain(9, TeamStyle.SMAS, FuzzyRules.bundled());
        told.instruct(spot(9, 0.4, 0.3));
        assertThat(told.decide(play().frame())).isNotEqualTo(untold.decide(play().frame()));
        told.instruct(Instructions.player(9, Strategy.CENTER, 0));
        assertThat(told.decide(play().tick(2).frame())).isEqualTo(untold.decide(play().tick(2).frame()));
        told.instruct(spot(9, 0.4, 0.3));
        told.instruct(Instructions.team(Strategy.TEAM_NONE, 0));
        assertThat(told.decide(play().tick(3).frame())).isEqualTo(untold.decide(play().tick(3).frame()));
    }

    @Test
    void theGoalieAndOurNearestToTheBallDoNotLeaveForASpot() {
        PlayerBrain keeper = new PlayerBrain(10, TeamStyle.SMAS, FuzzyRules.bundled());
        PlayerBrain plain = new PlayerBrain(10, TeamStyle.SMAS, FuzzyRules.bundled());
        keeper.instruct(spot(10, 0.4, 0.3));
        Scene s = Scene.of().ball(0.0, 0.0).robot(8, -0.07, 0, 0).robot(10, -1.3, 0, 0);
        assertThat(keeper.decide(s.frame())).isEqualTo(plain.decide(s.frame()));
        PlayerBrain carrier = new PlayerBrain(8, TeamStyle.SMAS, FuzzyRules.bundled());
        PlayerBrain driver = new PlayerBrain(8, TeamStyle.SMAS, FuzzyRules.bundled());
        carrier.instruct(spot(8, 0.4, 0.3));
        assertThat(carrier.decide(play().frame())).isEqualTo(driver.decide(play().frame()));
    }
}
