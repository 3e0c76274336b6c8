package org.smas.rcs.behaviour;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.DoubleRange;
import org.junit.jupiter.api.Test;
import org.smas.geom.Angles;
import org.smas.geom.BallPhysics;
import org.smas.geom.Vec2;

class BallInterceptionTest {

    @Test
    void aRobotOnTheBallsLineStepsTowardsTheBall() {
        Vec2 p = BallInterception.meetingPoint(new Vec2(0.6, 0), new Vec2(0, 0), new Vec2(0.5, 0));
        assertThat(p.y()).isCloseTo(0, within(1e-12));
        assertThat(p.x()).isBetween(0.0, 0.6 - BallPhysics.TOUCH);
    }

    @Test
    void aBallNobodyGetsAheadOfIsMetWhereItStops() {
        // far behind the ball: it stops 1.25 units on, and that is where to go
        Vec2 p = BallInterception.meetingPoint(new Vec2(-1.0, 0.5), new Vec2(0, 0), new Vec2(0.5, 0));
        assertThat(p.x()).isCloseTo(BallPhysics.stopDistance(BallPhysics.KICK_SPEED), within(1e-9));
    }

    @Property(tries = 300)
    void theMeetingPointIsOnTheLineAheadAndReachedBeforeTheBall(
            @ForAll @DoubleRange(min = -1, max = 1) double mx, @ForAll @DoubleRange(min = -0.7, max = 0.7) double my,
            @ForAll @DoubleRange(min = 0.15, max = 0.5) double speed,
            @ForAll @DoubleRange(min = -3.14, max = 3.14) double bearing) {
        Vec2 me = new Vec2(mx, my);
        Vec2 ball = new Vec2(0, 0);
        Vec2 p = BallInterception.meetingPoint(me, ball, Vec2.polar(speed, bearing));
        Vec2 along = p.minus(ball);
        double s = along.r();
        assertThat(s).isLessThanOrEqualTo(BallPhysics.stopDistance(speed) + 1e-9);
        assertThat(Angles.normalize(along.t() - bearing)).isCloseTo(0, within(1e-6));
        if (s < BallPhysics.stopDistance(speed) - 1e-9) {
            double mine = Math.max(0, me.distance(p) - BallPhysics.TOUCH) / BallPhysics.ROBOT_SPEED;
            assertThat(mine + BallInterception.SLACK_S).isLessThanOrEqualTo(BallPhysics.ballTime(s, speed) + 1e-9);
        }
    }

    @Test
    void aReceiverRunsAheadOntoABallThatPassesItsNearestPointFirst() {
        // the ball rolls east along y = 0.2 at kick speed; the receiver stands above it, level with a point of
        // the line the ball passes before it could get there: it must run ahead to meet it
        PlayerBrain receiver = new PlayerBrain(7, TeamStyle.SMAS, FuzzyRules.bundled());
        receiver.instruct(Instructions.pass(9, 7));
        Kinematics robot = new Kinematics(0.1, 0.6, -Math.PI / 2);
        double closest = Double.POSITIVE_INFINITY;
        for (int tick = 0; tick < 120; tick++) {
            double t = tick * Kinematics.DT;
            double bx = -0.2 + BallPhysics.KICK_SPEED * t - BallPhysics.DECELERATION * t * t / 2;
            closest = Math.min(closest, Math.hypot(robot.x - bx, robot.y - 0.2));
            if (closest < CatchPass.CAUGHT) {
                break;
            }
            robot.step(receiver.decide(Scene.of().ball(bx, 0.2).tick(tick).robot(9, -0.4, 0.2, 0)
                    .robot(7, robot.x, robot.y, robot.heading).frame()));
        }
        assertThat(closest).isLessThan(CatchPass.CAUGHT);
    }
}
