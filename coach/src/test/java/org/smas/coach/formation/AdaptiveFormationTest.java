package org.smas.coach.formation;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.function.IntPredicate;
import org.junit.jupiter.api.Test;
import org.smas.coach.CoachConfig;
import org.smas.coach.Frames;
import org.smas.coach.decisions.Decision;
import org.smas.coach.decisions.DecisionCycle;
import org.smas.coach.world.WorldModel;
import org.smas.protocol.PlayerInstruction;
import org.smas.protocol.Side;
import org.smas.protocol.Strategy;

class AdaptiveFormationTest {

    private static final IntPredicate ALL = id -> true;
    /** Our field players 6–9 (west), away from the ball at the centre spot. */
    private static final double[][] OURS = {{-0.6, 0.4}, {0.6, 0.4}, {-0.6, -0.4}, {0.6, -0.4}};

    /** Each of our field players with an opponent {@code gap} goal-side of it (in x), the ball on the centre spot. */
    private static Frames marked(double gap) {
        Frames f = Frames.frame().ball(0, 0).robot(10, -1.3, 0).robot(15, 1.3, 0);
        for (int i = 0; i < OURS.length; i++) {
            f = f.robot(6 + i, OURS[i][0], OURS[i][1]).robot(11 + i, OURS[i][0] + gap, OURS[i][1]);
        }
        return f;
    }

    private static WorldModel world(double gap) {
        WorldModel w = new WorldModel(Side.WEST).placeBall(0, 0).placeOurs(10, -1.3, 0).placeTheirs(15, 1.3, 0);
        for (int i = 0; i < OURS.length; i++) {
            w.placeOurs(6 + i, OURS[i][0], OURS[i][1]).placeTheirs(11 + i, OURS[i][0] + gap, OURS[i][1]);
        }
        return w;
    }

    @Test
    void theWatchSeesManMarkingOnlyAfterItsFirstWindow() {
        MarkingWatch watch = new MarkingWatch();
        WorldModel tight = world(0.15);
        for (int k = 1; k < MarkingWatch.FIRST_FRAMES; k++) {
            watch.update(tight, 4);
        }
        assertThat(watch.marking()).as("not before a window of play").isFalse();
        watch.update(tight, 4);
        assertThat(watch.marking()).isTrue();
    }

    /** Opponents on our side of our players, or keeping their distance, mark nobody. */
    @Test
    void opponentsBehindOurPlayersOrFarFromThemAreNoMarkers() {
        for (double gap : new double[] {-0.15, 0.4}) {
            MarkingWatch watch = new MarkingWatch();
            WorldModel w = world(gap);
            for (int k = 0; k < 2 * MarkingWatch.FIRST_FRAMES; k++) {
                watch.update(w, 4);
            }
            assertThat(watch.marking()).as("opponents %.2f goal-side", gap).isFalse();
        }
    }

    @Test
    void theWatchLetsGoWhenTheMarkingStops() {
        MarkingWatch watch = new MarkingWatch();
        WorldModel tight = world(0.15), loose = world(0.4);
        for (int k = 0; k < MarkingWatch.FIRST_FRAMES; k++) {
            watch.update(tight, 4);
        }
        int frames = 0;
        while (watch.marking() && frames < 10 * MarkingWatch.FIRST_FRAMES) {
            watch.update(loose, 4);
            frames++;
        }
        assertThat(watch.marking()).isFalse();
        // the share since kick-off falls below 0.5 when the loose frames equal the marked ones, not at the first
        assertThat(frames).isEqualTo(MarkingWatch.FIRST_FRAMES);
    }

    /** Marked man to man, the adaptive coach gives its sweeper and forward the design's backup and center roles. */
    @Test
    void theAdaptiveCoachPlaysTheDesignRolesAgainstManMarkers() {
        DecisionCycle cycle = new DecisionCycle(CoachConfig.builder().formation(Formation.ADAPTIVE).build());
        Decision changed = null;
        int at = -1;
        for (int k = 1; k <= MarkingWatch.FIRST_FRAMES + 5 && changed == null; k++) {
            Decision d = cycle.onFrame(marked(0.15).tag(k), ALL);
            if (d.forRobot(6) != null && d.forRobot(6).strategy() == Strategy.BACKUP) {
                changed = d;
                at = k;
            }
        }
        assertThat(changed).as("the roles change once the watch has seen a window").isNotNull();
        assertThat(at).isEqualTo(MarkingWatch.FIRST_FRAMES);
        assertThat(changed.forRobot(9)).isEqualTo(new PlayerInstruction(9, Strategy.CENTER, 0));
        assertThat(cycle.roles().role(6)).isEqualTo(Strategy.BACKUP);
        assertThat(cycle.roles().role(9)).isEqualTo(Strategy.CENTER);
        assertThat(cycle.roles().role(7)).isEqualTo(Strategy.OFFSIDE);
        assertThat(cycle.roles().playing()).isEqualTo(Formation.DESIGN);
    }

    @Test
    void aFixedFormationIgnoresTheMarking() {
        DecisionCycle cycle = new DecisionCycle(CoachConfig.builder().formation(Formation.FORWARD).build());
        for (int k = 1; k <= 2 * MarkingWatch.FIRST_FRAMES; k++) {
            cycle.onFrame(marked(0.15).tag(k), ALL);
        }
        assertThat(cycle.roles().role(6)).isEqualTo(Strategy.SWEEPER);
        assertThat(cycle.roles().role(9)).isEqualTo(Strategy.FORWARD);
    }
}
