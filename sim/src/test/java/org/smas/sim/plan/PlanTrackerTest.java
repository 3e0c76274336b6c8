package org.smas.sim.plan;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.smas.protocol.CoachInstruction;
import org.smas.protocol.PlayerInstruction;
import org.smas.protocol.SupportSpot;
import org.smas.protocol.TeamStrategy;

class PlanTrackerTest {
    private final PlanTracker tracker = new PlanTracker();

    private static CoachInstruction say(TeamStrategy team, List<PlayerInstruction> players, List<SupportSpot> spots) {
        return new CoachInstruction(1, 1, team, players, spots);
    }

    private static final List<PlayerInstruction> PASS_9_TO_7 =
            List.of(new PlayerInstruction(9, 3, 7), new PlayerInstruction(7, 5, 9));

    @Test
    void aPassOrderStandsThroughARefreshAndEndsWithGsNone() {
        tracker.apply(say(new TeamStrategy(5, 7), PASS_9_TO_7, List.of()), 40);
        assertThat(tracker.plan().pass()).isEqualTo(new CoachPlan.PlannedPass(9, 7, 40));
        // the role refresh repeats the order: still planned at 40
        tracker.apply(say(new TeamStrategy(5, 7), List.of(new PlayerInstruction(9, 3, 7)), List.of()), 49);
        assertThat(tracker.plannedTick(9, 7)).isEqualTo(40);
        tracker.apply(say(new TeamStrategy(0, 0), List.of(new PlayerInstruction(9, 4, 0)), List.of()), 60);
        assertThat(tracker.plan()).isEqualTo(CoachPlan.NONE);
        // a kick the coach has already seen off still belongs to the ended order; another pass does not
        assertThat(tracker.plannedTick(9, 7)).isEqualTo(40);
        assertThat(tracker.plannedTick(9, 8)).isEqualTo(-1);
    }

    @Test
    void anotherRoleForThePasserEndsTheOrder() {
        tracker.apply(say(new TeamStrategy(5, 7), PASS_9_TO_7, List.of()), 10);
        tracker.apply(say(null, List.of(new PlayerInstruction(9, 0, 0)), List.of()), 11); // goalie swap
        assertThat(tracker.plan().pass()).isNull();
    }

    @Test
    void supportSpotsStandWhileTheSameRobotIsAssisted() {
        tracker.apply(say(new TeamStrategy(5, 8), List.of(), List.of(new SupportSpot(9, 0.4, -0.3),
                new SupportSpot(6, -0.2, 0.5))), 5);
        assertThat(tracker.plan().spots()).extracting(SupportSpot::robotId).containsExactly(6, 9);
        tracker.apply(say(new TeamStrategy(5, 8), List.of(), List.of(new SupportSpot(9, 0.5, -0.2))), 6);
        assertThat(tracker.plan().spots()).contains(new SupportSpot(9, 0.5, -0.2), new SupportSpot(6, -0.2, 0.5));
        tracker.apply(say(new TeamStrategy(5, 7), PASS_9_TO_7, List.of()), 7); // another robot assisted
        assertThat(tracker.plan().spots()).isEmpty();
        assertThat(tracker.plan().pass()).isNotNull();
        tracker.apply(say(new TeamStrategy(5, 7), List.of(), List.of(new SupportSpot(8, 0.1, 0.1))), 8);
        tracker.apply(say(new TeamStrategy(0, 0), List.of(), List.of()), 9);
        assertThat(tracker.plan().isEmpty()).isTrue();
    }

    @Test
    void aPlayersInstructionWithoutItsSpotEndsItAndSilenceChangesNothing() {
        tracker.apply(say(new TeamStrategy(5, 8), List.of(), List.of(new SupportSpot(9, 0.4, -0.3),
                new SupportSpot(6, -0.2, 0.5))), 5);
        // 9 is told its role without a spot (the coach dropped it from support), 6 keeps its spot
        tracker.apply(say(null, List.of(new PlayerInstruction(9, 6, 0)), List.of()), 6);
        assertThat(tracker.plan().spots()).extracting(SupportSpot::robotId).containsExactly(6);
        // a refresh that carries the spot keeps it
        tracker.apply(say(null, List.of(new PlayerInstruction(6, 1, 0)), List.of(new SupportSpot(6, -0.2, 0.5))), 7);
        assertThat(tracker.plan().spots()).extracting(SupportSpot::robotId).containsExactly(6);
        var before = tracker.plan();
        assertThat(tracker.apply(say(null, List.of(), List.of()), 8)).isSameAs(before);
    }
}
