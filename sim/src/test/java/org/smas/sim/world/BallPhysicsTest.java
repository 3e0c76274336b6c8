package org.smas.sim.world;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;
import static org.smas.sim.world.WorldFixtures.DT;
import static org.smas.sim.world.WorldFixtures.parked;
import static org.smas.sim.world.WorldFixtures.speed;

import org.junit.jupiter.api.Test;
import org.smas.geom.BallPhysics;

class BallPhysicsTest {

    @Test
    void rollingBallDeceleratesSteadilyAndStopsAfterTheFrictionDistance() {
        World w = parked(1);
        w.placeBall(-0.6, 0.3);
        w.setBallVelocity(0.5, 0);
        double previous = speed(w);
        int steps = 0;
        while (speed(w) > 0 && steps < 1000) {
            w.step(DT);
            steps++;
            assertThat(speed(w)).isLessThan(previous);
            assertThat(previous - speed(w)).isLessThanOrEqualTo(GolfBall.DECELERATION * DT + 1e-12);
            previous = speed(w);
        }
        // v²/2a = 0.25 / 0.2 = 1.25 m in v/a = 5 s
        assertThat(steps).isEqualTo((int) Math.round(0.5 / GolfBall.DECELERATION / DT));
        assertThat(w.ballX() - -0.6).isCloseTo(1.25, within(1e-9));
        double x = w.ballX();
        w.step(DT);
        assertThat(w.ballX()).isEqualTo(x);
    }

    @Test
    void bouncesOffTheSideWallWithTheMirroredAngle() {
        World w = parked(1);
        w.placeBall(0, 0.6);
        double angle = Math.toRadians(35);
        w.setBallVelocity(0.4 * Math.cos(angle), 0.4 * Math.sin(angle));
        double maxY = 0;
        for (int i = 0; i < 40; i++) {
            w.step(DT);
            maxY = Math.max(maxY, w.ballY());
        }
        assertThat(maxY).isLessThanOrEqualTo(org.smas.geom.Field.HALF_WIDTH - GolfBall.RADIUS);
        assertThat(w.ballVy()).isNegative();
        assertThat(Math.atan2(w.ballVy(), w.ballVx())).isCloseTo(-angle, within(1e-12));
    }

    @Test
    void bouncesOffTheEndWallBesideTheGoal() {
        World w = parked(1);
        Referee ref = new Referee(DT);
        w.placeBall(1.2, 0.4);
        double angle = Math.toRadians(20);
        w.setBallVelocity(0.45 * Math.cos(angle), 0.45 * Math.sin(angle));
        boolean bounced = false;
        for (int i = 0; i < 60; i++) {
            w.step(DT);
            assertThat(ref.judge(w)).isNotIn(Referee.Call.WEST_SCORES, Referee.Call.EAST_SCORES);
            assertThat(w.ballX()).isLessThanOrEqualTo(org.smas.geom.Field.HALF_LENGTH - GolfBall.RADIUS);
            if (w.ballVx() < 0) {
                bounced = true;
                assertThat(Math.atan2(w.ballVy(), w.ballVx())).isCloseTo(Math.PI - angle, within(1e-12));
                break;
            }
        }
        assertThat(bounced).isTrue();
        assertThat(ref.scoreWest()).isZero();
    }

    @Test
    void goalCountsOnlyBetweenThePosts() {
        for (double y : new double[] {0.0, 0.2, -0.24}) {
            World w = parked(1);
            Referee ref = new Referee(DT);
            w.placeBall(1.2, y);
            w.setBallVelocity(0.5, 0);
            Referee.Call call = Referee.Call.PLAY_ON;
            for (int i = 0; i < 60 && call == Referee.Call.PLAY_ON; i++) {
                w.step(DT);
                call = ref.judge(w);
            }
            assertThat(call).as("shot at y=%s", y).isEqualTo(Referee.Call.WEST_SCORES);
            assertThat(ref.scoreWest()).isEqualTo(1);
        }
        for (double y : new double[] {0.26, -0.3, 0.6}) {
            World w = parked(1);
            Referee ref = new Referee(DT);
            w.placeBall(-1.2, y);
            w.setBallVelocity(-0.5, 0);
            for (int i = 0; i < 60; i++) {
                w.step(DT);
                assertThat(ref.judge(w)).as("shot at y=%s", y).isNotEqualTo(Referee.Call.EAST_SCORES);
            }
            assertThat(ref.scoreEast()).isZero();
            assertThat(w.ballVx()).isPositive();
        }
    }

    @Test
    void goalResetsToKickOffByTheTeamScoredAgainst() {
        World w = parked(1);
        Referee ref = new Referee(DT);
        w.placeBall(-1.36, 0.1);
        w.setBallVelocity(-0.3, 0);
        Referee.Call call = Referee.Call.PLAY_ON;
        for (int i = 0; i < 10 && call == Referee.Call.PLAY_ON; i++) {
            w.step(DT);
            call = ref.judge(w);
        }
        assertThat(call).isEqualTo(Referee.Call.EAST_SCORES);
        assertThat(w.ballX()).isZero();
        assertThat(w.ballY()).isZero();
        assertThat(speed(w)).isZero();
        // west was scored against: west kicks off with its driver (id 8, player 3) at (-0.15, 0)
        int westDriver = World.indexOf(8);
        assertThat(w.robotX(westDriver)).isEqualTo(-0.15);
        assertThat(w.robotY(westDriver)).isEqualTo(0.0);
        // east receives: its driver (id 13) stands back at (0.5, -0.25), facing west
        int eastDriver = World.indexOf(13);
        assertThat(w.robotX(eastDriver)).isEqualTo(0.5);
        assertThat(w.robotY(eastDriver)).isEqualTo(-0.25);
        assertThat(w.robotHeading(eastDriver)).isEqualTo(Math.PI);
        assertThat(w.robotHeading(westDriver)).isEqualTo(0.0);
    }

    @Test
    void ballRunningIntoARobotHoldsAndBouncesBack() {
        World w = parked(1);
        int r = 0;
        w.placeRobot(r, 0.3, 0.0, 0);
        w.placeBall(0.0, 0.0);
        w.setBallVelocity(0.4, 0);
        for (int i = 0; i < 40; i++) {
            w.step(DT);
            double d = Math.hypot(w.ballX() - w.robotX(r), w.ballY() - w.robotY(r));
            assertThat(d).isGreaterThanOrEqualTo(GolfBall.ROBOT_CONTACT - 1e-12);
        }
        assertThat(w.ballVx()).isNegative();
    }

    @Test
    void stoppedBallAwayFromTheCentreIsPutBackAfterAboutHalfASecond() {
        World w = parked(1);
        Referee ref = new Referee(DT);
        ref.openMatch(w);
        // everyone out of the way again
        World fresh = parked(1);
        for (int i = 0; i < World.ROBOTS; i++) {
            w.placeRobot(i, fresh.robotX(i), fresh.robotY(i), Math.PI / 2);
        }
        w.placeBall(0.5, 0.3);
        int ticks = 0;
        Referee.Call call = Referee.Call.PLAY_ON;
        while (call == Referee.Call.PLAY_ON && ticks < 200) {
            w.step(DT);
            call = ref.judge(w);
            ticks++;
        }
        assertThat(call).isEqualTo(Referee.Call.STUCK_BALL_RESET);
        assertThat(ticks * DT).isBetween(0.3, 1.0);
        assertThat(w.ballX()).isZero();
        assertThat(w.ballY()).isZero();
    }

    @Test
    void aBallInMotionIsNotStuck() {
        World w = parked(1);
        Referee ref = new Referee(DT);
        w.placeBall(-1.0, 0.3);
        w.setBallVelocity(0.3, 0);
        for (int i = 0; i < 40; i++) {
            w.step(DT);
            assertThat(ref.judge(w)).isEqualTo(Referee.Call.PLAY_ON);
        }
    }

    @Test
    void shotClockReturnsTheBallToTheCentreAfterAMinuteWithoutAGoal() {
        World w = parked(1);
        Referee ref = new Referee(DT);
        long limit = Math.round(BallPhysics.SHOT_CLOCK_SECONDS / DT);
        Referee.Call call = Referee.Call.PLAY_ON;
        long tick = 0;
        while (tick < limit + 5) {
            // keep the ball rolling along the north side so that it is never stuck
            if (speed(w) < 0.2) {
                w.placeBall(w.ballX() > 0 ? -1.0 : 1.0, 0.5);
                w.setBallVelocity(w.ballX() > 0 ? -0.4 : 0.4, 0);
            }
            w.step(DT);
            call = ref.judge(w);
            tick++;
            if (call != Referee.Call.PLAY_ON) {
                break;
            }
        }
        assertThat(call).isEqualTo(Referee.Call.SHOT_CLOCK_RESET);
        assertThat(tick).isEqualTo(limit);
        assertThat(w.ballX()).isZero();
    }
}
