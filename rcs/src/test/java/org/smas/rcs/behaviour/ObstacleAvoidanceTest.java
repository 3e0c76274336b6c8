package org.smas.rcs.behaviour;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;
import org.smas.geom.Angles;
import org.smas.geom.Vec2;

class ObstacleAvoidanceTest {
    private final ObstacleAvoidance avoidance = new ObstacleAvoidance(FuzzyRules.bundled().avoidance());
    private final Move move = new Move();

    /** Robot 8 at the centre facing east; one opponent (11) placed; target 0.8 ahead. */
    private WorldView view(double obstacleX, double obstacleY) {
        WorldView w = new WorldView(8);
        w.update(Scene.of().ball(0, -0.5).robot(8, 0, 0, 0).robot(11, obstacleX, obstacleY, Math.PI).frame());
        return w;
    }

    @Test
    void obstacleAheadOnTheLeftTurnsMeRight() {
        avoidance.goTo(view(0.2, 0.03), new Vec2(0.8, 0), 1, move);
        assertThat(move.heading).isNegative();
        assertThat(move.speed).isPositive();
    }

    @Test
    void obstacleAheadOnTheRightTurnsMeLeft() {
        avoidance.goTo(view(0.2, -0.03), new Vec2(0.8, 0), 1, move);
        assertThat(move.heading).isPositive();
    }

    @Test
    void aNearerObstacleTurnsMeMoreThanAFartherOne() {
        avoidance.goTo(view(0.16, 0.03), new Vec2(0.8, 0), 1, move);
        double near = -move.heading;
        avoidance.goTo(view(0.30, 0.056), new Vec2(0.8, 0), 1, move);
        double far = -move.heading;
        assertThat(near).isGreaterThan(far);
    }

    @Test
    void touchingMakesMeFleeStraightAwayAtTopSpeed() {
        avoidance.goTo(view(0.08, 0.08), new Vec2(0.8, 0), 0.3, move);
        assertThat(Angles.difference(move.heading, Math.atan2(-0.08, -0.08))).isCloseTo(0, within(1e-9));
        assertThat(move.speed).isEqualTo(1.0);
    }

    @Test
    void aRobotBeyondTheTargetIsNotInTheWay() {
        avoidance.goTo(view(0.6, 0.02), new Vec2(0.3, 0.1), 1, move);
        assertThat(move.heading).isCloseTo(new Vec2(0.3, 0.1).t(), within(1e-12));
        assertThat(move.speed).isEqualTo(1.0);
    }

    @Test
    void farObstaclesDoNotDeflectMe() {
        avoidance.goTo(view(0.7, 0.3), new Vec2(0.8, 0), 1, move);
        assertThat(move.heading).isCloseTo(0, within(Angles.radians(1.5)));
    }
}
