package org.smas.sim.world;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;
import static org.smas.sim.world.WorldFixtures.DT;
import static org.smas.sim.world.WorldFixtures.parked;
import static org.smas.sim.world.WorldFixtures.speed;

import org.junit.jupiter.api.Test;
import org.smas.geom.Angles;
import org.smas.geom.Field;

class RobotPhysicsTest {

    @Test
    void turnsTowardsTheCommandedHeadingAtABoundedRateAndMovesWhileTurning() {
        World w = parked(1);
        int r = 0;
        w.placeRobot(r, -0.5, 0.2, 0);
        w.command(r, Math.PI, 0.5, false);
        double maxTurn = SocSmall.TURN_RATE * DT;
        double before = w.robotHeading(r);
        w.step(DT);
        assertThat(Math.abs(Angles.difference(w.robotHeading(r), before))).isCloseTo(maxTurn, within(1e-12));
        double moved = Math.hypot(w.robotX(r) + 0.5, w.robotY(r) - 0.2);
        assertThat(moved).isCloseTo(0.5 * SocSmall.TOP_SPEED * DT, within(1e-12));
        // half a turn at 2π rad/s takes 0.5 s = 20 steps
        for (int i = 1; i < 20; i++) {
            w.step(DT);
        }
        assertThat(Angles.difference(w.robotHeading(r), Math.PI)).isCloseTo(0, within(1e-9));
    }

    @Test
    void speedIsTheCommandedFractionOfTopSpeedClippedToOne() {
        World w = parked(1);
        int r = 0;
        w.placeRobot(r, -0.5, 0.2, 0);
        w.command(r, 0, 7.0, false);
        w.step(DT);
        assertThat(w.robotX(r) + 0.5).isCloseTo(SocSmall.TOP_SPEED * DT, within(1e-12));
        w.command(r, 0, -3.0, false);
        double x = w.robotX(r);
        w.step(DT);
        assertThat(w.robotX(r)).isEqualTo(x);
    }

    @Test
    void robotSlidesAlongAWallAndNeverLeavesTheField() {
        World w = parked(1);
        int r = 0;
        w.placeRobot(r, 0, 0.6, 0);
        w.command(r, Math.toRadians(45), 1, false);
        for (int i = 0; i < 200; i++) {
            w.step(DT);
        }
        assertThat(w.robotY(r)).isLessThanOrEqualTo(Field.HALF_WIDTH - SocSmall.RADIUS);
        assertThat(w.robotX(r)).isGreaterThan(0.8);
    }

    @Test
    void robotDrivingIntoAnotherIsStoppedShortOfOverlap() {
        World w = parked(1);
        w.placeRobot(0, -0.3, 0.2, 0);
        w.placeRobot(5, 0.0, 0.2, Math.PI);
        w.command(0, 0, 1, false);
        w.command(5, Math.PI, 1, false);
        for (int i = 0; i < 100; i++) {
            w.step(DT);
            double d = Math.hypot(w.robotX(0) - w.robotX(5), w.robotY(0) - w.robotY(5));
            assertThat(d).isGreaterThanOrEqualTo(2 * SocSmall.RADIUS);
        }
        double d = Math.hypot(w.robotX(0) - w.robotX(5), w.robotY(0) - w.robotY(5));
        assertThat(d).isLessThan(2 * SocSmall.RADIUS + SocSmall.TOP_SPEED * DT * 2);
    }

    @Test
    void drivingIntoTheBallPushesItAlongAtTheRobotsSpeed() {
        World w = parked(1);
        int r = 0;
        w.placeRobot(r, -0.3, 0.2, 0);
        w.placeBall(-0.2, 0.2);
        w.command(r, 0, 1, false);
        int touches = 0;
        for (int i = 0; i < 20; i++) {
            w.step(DT);
            if (w.touchedBy() == World.idOf(r)) {
                touches++;
            }
        }
        assertThat(touches).isPositive();
        assertThat(Math.hypot(w.ballX() - w.robotX(r), w.ballY() - w.robotY(r)))
                .isGreaterThan(GolfBall.ROBOT_CONTACT - 1e-9);
        assertThat(w.ballX()).isGreaterThan(w.robotX(r));
        assertThat(w.ballX() - -0.2).isGreaterThan(0.5 * 20 * SocSmall.TOP_SPEED * DT);
        assertThat(speed(w)).isLessThanOrEqualTo(SocSmall.TOP_SPEED + 1e-12);
    }

    @Test
    void kickNeedsTheBallAtTheKickSpotAndLaunchesItAlongTheHeadingPlusNoise() {
        World w = parked(3);
        int r = 0;
        double h = 0.7;
        w.placeRobot(r, 0, 0, h);
        w.placeBall(0.5, 0.3);
        w.command(r, h, 0, true);
        w.step(DT);
        assertThat(speed(w)).as("ball out of reach").isZero();
        assertThat(w.kickedBy()).isZero();

        w.placeBall(SocSmall.KICK_SPOT_OFFSET * Math.cos(h) + 0.01, SocSmall.KICK_SPOT_OFFSET * Math.sin(h));
        w.step(DT);
        assertThat(w.kickedBy()).isEqualTo(World.idOf(r));
        assertThat(speed(w)).isCloseTo(SocSmall.KICK_SPEED, within(1e-12));
        double dir = Math.atan2(w.ballVy(), w.ballVx());
        assertThat(dir - h).isBetween(0.0, GolfBall.NOISE_MAX);
    }

    @Test
    void sameSeedSameNoiseDifferentSeedDifferentNoise() {
        double[] a = kickDirections(11);
        double[] b = kickDirections(11);
        double[] c = kickDirections(12);
        assertThat(a).containsExactly(b);
        assertThat(a).isNotEqualTo(c);
    }

    private static double[] kickDirections(long seed) {
        World w = parked(seed);
        double[] out = new double[5];
        for (int k = 0; k < out.length; k++) {
            w.placeRobot(0, 0, 0, 0);
            w.command(0, 0, 0, true);
            w.placeBall(SocSmall.KICK_SPOT_OFFSET, 0);
            w.step(DT);
            out[k] = Math.atan2(w.ballVy(), w.ballVx());
        }
        return out;
    }
}
