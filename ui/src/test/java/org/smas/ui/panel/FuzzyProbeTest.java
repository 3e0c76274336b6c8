package org.smas.ui.panel;

import org.smas.report.Score;
import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.smas.fcl.FuzzyEvaluator;
import org.smas.protocol.GameState;
import org.smas.protocol.ObjectIds;
import org.smas.rcs.behaviour.FuzzyRules;
import org.smas.sim.ClockMode;
import org.smas.sim.RobotView;
import org.smas.sim.WorldSnapshot;

/** The fuzzy view's inputs, computed from a frame, against the design's worked example and plain geometry. */
class FuzzyProbeTest {
    private static final double R = 0.06;

    private final FuzzyProbe probe = new FuzzyProbe(FuzzyRules.bundled());

    @Test
    void passAngleInputsReproduceTheDesignsWorkedExample() {
        // DESIGN.md §6: ball (0,0), receiver (1,0); opponent 11 → 4.0 R, 30° → −0.3739; 12 → 7.0 R, −50° → +0.2155
        WorldSnapshot s = snapshot(0, 0, Map.of(7, new double[] {1.0, 0.0}, 11, new double[] {0.2078, 0.1199},
                12, new double[] {0.2699, -0.3217}));
        FuzzyProbe.Reading r = probe.read(s, 7);
        assertThat(r.pass()).hasSize(2);
        FuzzyProbe.PassInput o11 = r.pass().stream().filter(p -> p.opponentId() == 11).findFirst().orElseThrow();
        FuzzyProbe.PassInput o12 = r.pass().stream().filter(p -> p.opponentId() == 12).findFirst().orElseThrow();
        assertThat(o11.distance()).isCloseTo(4.0, within(0.01));
        assertThat(o11.angle()).isCloseTo(30.0, within(0.05));
        assertThat(o11.correction()).isCloseTo(-0.3739, within(0.0005));
        assertThat(o12.distance()).isCloseTo(7.0, within(0.01));
        assertThat(o12.angle()).isCloseTo(50.0, within(0.05));
        assertThat(o12.correction()).isCloseTo(0.2155, within(0.0005));
        assertThat(r.passCorrection()).isCloseTo(-0.1584, within(0.0005));
    }

    @Test
    void avoidanceInputsAreTheRimGapAndTheAngleBetweenBallAndObstacle() {
        WorldSnapshot s = snapshot(1.0, 0.0, Map.of(6, new double[] {0, 0}, 11, new double[] {0.3, 0.1}));
        FuzzyProbe.Reading r = probe.read(s, 6);
        FuzzyProbe.Avoidance a = r.avoidance();
        assertThat(a.obstacleId()).isEqualTo(11);
        assertThat(a.fleeing()).isFalse();
        assertThat(a.distance()).isCloseTo((Math.hypot(0.3, 0.1) - 2 * R) / R, within(1e-9));
        assertThat(a.angle()).isCloseTo(Math.toDegrees(Math.atan2(0.1, 0.3)), within(1e-9));
        FuzzyEvaluator e = FuzzyRules.bundled().avoidance().newEvaluator();
        e.setVariable("distance", a.distance());
        e.setVariable("angle", a.angle());
        e.evaluate();
        assertThat(a.turn()).isEqualTo(e.getVariable("turn"));
        assertThat(a.speed()).isEqualTo(e.getVariable("speed"));
        // near (≈3.3 R rim gap: between far and veryFar) and at a small angle: it turns away
        assertThat(a.turn()).isGreaterThan(0);
    }

    @Test
    void nothingInTheWayMeansNoFuzzyStepAndTouchingMeansFleeing() {
        FuzzyProbe.Reading clear = probe.read(snapshot(0.5, 0.0, Map.of(6, new double[] {0, 0})), 6);
        assertThat(clear.avoidance().obstacleId()).isZero();
        assertThat(clear.avoidance().evaluated()).isFalse();
        FuzzyProbe.Reading touching = probe.read(snapshot(0.5, 0.0, Map.of(6, new double[] {0, 0},
                12, new double[] {0.1, 0.0})), 6);
        assertThat(touching.avoidance().obstacleId()).isEqualTo(12);
        assertThat(touching.avoidance().fleeing()).isTrue();
    }

    /** Ball at (bx, by); robots at the given positions, the others parked far from the play in the corners. */
    private static WorldSnapshot snapshot(double bx, double by, Map<Integer, double[]> placed) {
        List<RobotView> robots = new ArrayList<>();
        for (int id = ObjectIds.WEST_FIRST; id <= ObjectIds.EAST_LAST; id++) {
            double[] p = placed.get(id);
            if (p == null) {
                int k = id % 5;
                p = new double[] {id <= ObjectIds.WEST_LAST ? -1.3 : 1.3, -0.7 + 0.35 * k};
            }
            robots.add(new RobotView(id, ObjectIds.sideOf(id), p[0], p[1], 0, false, false, 0, 0, false));
        }
        return new WorldSnapshot(new WorldSnapshot.Time(10, 1000, 25, GameState.RUNNING, ClockMode.REALTIME),
                new Score(0, 0), List.of(), new WorldSnapshot.Ball(bx, by, 0, 0, 0), robots,
                new WorldSnapshot.Traffic(10, 0), null);
    }
}
