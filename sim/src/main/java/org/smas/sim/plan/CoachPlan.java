package org.smas.sim.plan;

import java.util.List;
import org.smas.protocol.SupportSpot;

/**
 * What the coach has told its team, as far as a view draws it: the pass it ordered (if one is on) and the
 * support spots robots should get open at. Immutable; built by {@link PlanTracker} from instruction copies.
 *
 * @param pass  the pass order in force, or {@code null}
 * @param spots the support spots in force, by robot id
 */
public record CoachPlan(PlannedPass pass, List<SupportSpot> spots) {
    /** Nothing ordered. */
    public static final CoachPlan NONE = new CoachPlan(null, List.of());

    /**
     * A pass order: {@code passer} is to pass to {@code receiver} ({@code ID p 3 r}).
     *
     * @param plannedTick the tick of the instruction that ordered it
     */
    public record PlannedPass(int passer, int receiver, long plannedTick) {
    }

    public CoachPlan {
        spots = List.copyOf(spots);
    }

    public boolean isEmpty() {
        return pass == null && spots.isEmpty();
    }
}
