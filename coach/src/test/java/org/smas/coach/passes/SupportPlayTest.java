package org.smas.coach.passes;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.function.IntPredicate;
import org.junit.jupiter.api.Test;
import org.smas.coach.CoachConfig;
import org.smas.coach.Frames;
import org.smas.coach.decisions.Decision;
import org.smas.coach.decisions.DecisionCycle;
import org.smas.coach.roles.RoleBook;
import org.smas.coach.world.WorldModel;
import org.smas.protocol.PlayerInstruction;
import org.smas.protocol.Side;
import org.smas.protocol.Strategy;
import org.smas.protocol.SupportSpot;
import org.smas.protocol.TeamStrategy;

class SupportPlayTest {
    private static final IntPredicate ALL = id -> true;

    /** Our driver 8 has the ball at the centre spot; 9 (center) can support; one opponent guards the upper side. */
    private static Frames attack() {
        return Frames.frame().ball(0, 0).robot(8, -0.07, 0).robot(9, -0.2, 0.4).robot(6, -0.5, 0)
                .robot(7, 1.1, 0.1).robot(10, -1.3, 0).robot(15, 1.28, 0).robot(13, 0.35, 0.3).robot(11, -0.8, 0);
    }

    private static WorldModel world(Frames f) {
        WorldModel w = new WorldModel(Side.WEST);
        w.update(f.tag(1));
        return w;
    }

    @Test
    void theCenterGetsAnOpenSpotAheadOfTheBallWithinPassRange() {
        WorldModel w = world(attack());
        SupportPlanner.Spot[] spots = new SupportPlanner(1).plan(w, new RoleBook(Side.WEST), ALL);
        assertThat(spots).hasSize(1);
        SupportPlanner.Spot s = spots[0];
        assertThat(w.ourId(s.slot())).isEqualTo(9);
        assertThat(s.x()).isGreaterThan(w.ballX());
        double d = Math.hypot(s.x(), s.y());
        assertThat(d).isBetween(0.3, 0.8);
        // away from the opponent guarding the upper side, and the pass there beats every opponent
        assertThat(Math.hypot(s.x() - 0.35, s.y() - 0.3)).isGreaterThan(0.2);
        InterceptionModel.Lane lane = InterceptionModel.lane(w, 0, 0, s.x(), s.y(), s.x(), s.y(), w.ourSlot(8),
                s.slot(), InterceptionModel.KICK_DELAY_S);
        assertThat(lane).isNotNull();
        assertThat(lane.marginS()).isGreaterThanOrEqualTo(SupportPlanner.MIN_MARGIN_S);
        // and the §4 pattern would let the carrier pass there (their keeper in its goal exempt)
        assertThat(PassPlanner.goodPosition(w, s.x(), s.y(), true)).isTrue();
        assertThat(PassPlanner.clearPassingArea(w, 0, 0, s.x(), s.y(), true)).isTrue();
    }

    @Test
    void goalieBackupAndOffsideStayInTheirRolesAndNobodySupportsWithoutTheBall() {
        WorldModel w = world(attack());
        SupportPlanner.Spot[] three = new SupportPlanner(3).plan(w, new RoleBook(Side.WEST), ALL);
        assertThat(three).extracting(s -> w.ourId(s.slot())).containsOnly(9);
        WorldModel theirs = world(attack().robot(12, 0.02, 0.02));
        assertThat(new SupportPlanner(2).plan(theirs, new RoleBook(Side.WEST), ALL)).isEmpty();
        assertThat(new SupportPlanner(0).plan(w, new RoleBook(Side.WEST), ALL)).isEmpty();
    }

    @Test
    void theCoachSendsTheSpotWithTheAssistAndEndsItSoonAfterLosingTheBall() {
        DecisionCycle cycle = new DecisionCycle(CoachConfig.builder().supporters(1).build());
        Decision d = cycle.onFrame(attack().tag(0), ALL);
        assertThat(d.team()).isEqualTo(new TeamStrategy(Strategy.TEAM_ASSIST, 8));
        assertThat(d.spots()).extracting(SupportSpot::robotId).containsExactly(9);
        assertThat(d.forRobot(9)).isEqualTo(new PlayerInstruction(9, Strategy.FORWARD, 0));
        // the same frames again: nothing moved, nothing is said
        for (int t = 1; t < SupportPlay.PLAN_EVERY * 2; t++) {
            assertThat(cycle.onFrame(attack().tag(t), ALL).spots()).isEmpty();
        }
        // an opponent takes the ball: support ends after a few frames, with the team strategy back to none
        Decision end = null;
        int t = 100;
        for (int i = 0; i < SupportPlay.LOST_FRAMES; i++) {
            end = cycle.onFrame(attack().robot(12, 0.02, 0.02).tag(t++), ALL);
        }
        assertThat(end.team()).isEqualTo(new TeamStrategy(Strategy.TEAM_NONE, 0));
        assertThat(end.forRobot(9)).isEqualTo(new PlayerInstruction(9, Strategy.FORWARD, 0));
        assertThat(end.spots()).isEmpty();
    }

    @Test
    void anEastCoachSendsTheMirroredSpotInFieldCoordinates() {
        Decision west = new DecisionCycle(CoachConfig.builder().supporters(1).build()).onFrame(attack().tag(0), ALL);
        Frames mirrored = Frames.frame().ball(0, 0).robot(13, 0.07, 0).robot(14, 0.2, -0.4).robot(11, 0.5, 0)
                .robot(12, -1.1, -0.1).robot(15, 1.3, 0).robot(10, -1.28, 0).robot(8, -0.35, -0.3).robot(6, 0.8, 0);
        Decision east = new DecisionCycle(CoachConfig.builder().side(Side.EAST).supporters(1).build())
                .onFrame(mirrored.tag(0), ALL);
        SupportSpot w = west.spots().get(0);
        SupportSpot e = east.spots().get(0);
        assertThat(e.robotId()).isEqualTo(14);
        assertThat(e.x()).isCloseTo(-w.x(), org.assertj.core.data.Offset.offset(1e-12));
        assertThat(e.y()).isCloseTo(-w.y(), org.assertj.core.data.Offset.offset(1e-12));
    }
}
