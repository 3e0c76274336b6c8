package org.smas.sim.plan;

import java.util.ArrayList;
import java.util.List;
import org.smas.protocol.SupportSpot;

/**
 * What the coach has told its team, as far as a view draws it: the pass it ordered (if one is on) and the
 * support spots robots should get open at. When two coached teams meet, one plan shows both coaches' orders
 * ({@link #join}). Immutable; built by {@link PlanTracker} from instruction copies.
 *
 * @param pass      the pass order in force, or {@code null}
 * @param spots     the support spots in force, by robot id
 * @param otherPass the other coach's pass order in force, or {@code null} (a match of two coached teams)
 */
public record CoachPlan(PlannedPass pass, List<SupportSpot> spots, PlannedPass otherPass) {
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

    /** One coach's plan. */
    public CoachPlan(PlannedPass pass, List<SupportSpot> spots) {
        this(pass, spots, null);
    }

    /** Both coaches' plans in one (their robot ids differ). */
    public static CoachPlan join(CoachPlan a, CoachPlan b) {
        if (b.isEmpty()) {
            return a;
        }
        if (a.isEmpty()) {
            return b;
        }
        List<SupportSpot> spots = new ArrayList<>(a.spots);
        spots.addAll(b.spots);
        return a.pass == null ? new CoachPlan(b.pass, spots) : new CoachPlan(a.pass, spots, b.pass);
    }

    /** Every pass order in force: none, one, or one per coach. */
    public List<PlannedPass> passes() {
        return pass == null ? List.of() : otherPass == null ? List.of(pass) : List.of(pass, otherPass);
    }

    public boolean isEmpty() {
        return pass == null && spots.isEmpty();
    }
}
