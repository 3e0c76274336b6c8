package org.smas.sim.plan;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.smas.protocol.CoachInstruction;
import org.smas.protocol.PlayerInstruction;
import org.smas.protocol.Side;
import org.smas.protocol.SupportSpot;
import org.smas.protocol.TeamStrategy;

/** Two coaches' plans side by side: neither coach's words end the other's orders, live or from a log. */
class TeamPlansTest {
    /** {@code passer} is to pass to {@code receiver}: the team assists the receiver. */
    private static CoachInstruction pass(int passer, int receiver) {
        return new CoachInstruction(1, 1, new TeamStrategy(5, receiver),
                List.of(new PlayerInstruction(passer, 3, receiver), new PlayerInstruction(receiver, 5, passer)));
    }

    /** The coach ends its pass: the team strategy goes back to none. */
    private static final CoachInstruction END = new CoachInstruction(2, 2, new TeamStrategy(0, 0), List.of());

    @Test
    void eachSidesPassStandsUntilItsOwnCoachEndsIt() {
        TeamPlans plans = new TeamPlans();
        plans.apply(Side.WEST, pass(7, 9), 10);
        CoachPlan both = plans.apply(Side.EAST, pass(12, 14), 11);
        assertThat(both.passes()).extracting(CoachPlan.PlannedPass::passer).containsExactly(7, 12);
        CoachPlan after = plans.apply(Side.EAST, END, 20); // the east coach's GS 0 0 names no robot
        assertThat(after.passes()).containsExactly(new CoachPlan.PlannedPass(7, 9, 10));
        assertThat(plans.plannedTick(7, 9)).isEqualTo(10);
        assertThat(plans.plannedTick(12, 14)).as("the ended order still owns its kick").isEqualTo(11);
    }

    @Test
    void aLogsLinesGoToTheSideOfTheRobotsTheyName() {
        TeamPlans plans = new TeamPlans();
        plans.apply(pass(7, 9), 10);
        plans.apply(pass(12, 14), 11);
        // a line naming no robot belongs with the line before it (the coach that just spoke)
        CoachPlan plan = plans.apply(END, 12);
        assertThat(plan.passes()).containsExactly(new CoachPlan.PlannedPass(7, 9, 10));
        assertThat(TeamPlans.sideOf(new CoachInstruction(3, 3, null, List.of(), List.of(new SupportSpot(13, 0, 0)))))
                .isEqualTo(Side.EAST);
        assertThat(TeamPlans.sideOf(END)).isNull();
    }

    @Test
    void oneCoachsPlanIsShownAsItWas() {
        TeamPlans plans = new TeamPlans();
        CoachPlan west = plans.apply(Side.WEST, pass(7, 9), 10);
        assertThat(west.otherPass()).isNull();
        assertThat(west.passes()).hasSize(1);
        assertThat(CoachPlan.join(west, CoachPlan.NONE)).isSameAs(west);
    }
}
