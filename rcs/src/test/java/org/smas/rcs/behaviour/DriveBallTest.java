package org.smas.rcs.behaviour;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;
import org.smas.geom.Vec2;

/** Robot 8 (player 3, the designated ball driver). */
class DriveBallTest {

    private static Command decide(int id, TeamStyle style, Scene s) {
        return new PlayerBrain(id, style, FuzzyRules.bundled()).decide(s.frame());
    }

    /** Ball at the kick spot of a robot at (x, y) with heading h. */
    private static Scene ballAtKicker(double x, double y, double h) {
        Vec2 spot = new Vec2(x, y).plus(Vec2.polar(0.06, h));
        return Scene.of().ball(spot.x(), spot.y()).robot(8, x, y, h);
    }

    @Test
    void kicksWhenAlignedWithTheirGoal() {
        assertThat(decide(8, TeamStyle.SMAS, ballAtKicker(0.6, 0.05, 0)).kick()).isTrue();
        // aimed at the goal from an angle
        double h = Math.atan2(0 - 0.3, 1.37 - 0.7);
        assertThat(decide(8, TeamStyle.SMAS, ballAtKicker(0.7, 0.3, h)).kick()).isTrue();
    }

    @Test
    void doesNotKickWhenAimedBesideTheGoal() {
        // ball at the kicker but the kick would pass 0.4 above the goal centre
        double h = Math.atan2(0.45, 1.37 - 0.6);
        assertThat(decide(8, TeamStyle.SMAS, ballAtKicker(0.6, 0.0, h)).kick()).isFalse();
    }

    @Test
    void doesNotKickWhenFacingAway() {
        assertThat(decide(8, TeamStyle.SMAS, ballAtKicker(0.6, 0.0, Math.PI)).kick()).isFalse();
    }

    @Test
    void doesNotShootFromOutOfRange() {
        assertThat(decide(8, TeamStyle.SMAS, ballAtKicker(-0.2, 0.0, 0)).kick()).isFalse();
        // DMod shoots from under 0.9 only
        assertThat(decide(8, TeamStyle.DMOD, ballAtKicker(0.4, 0.0, 0)).kick()).isFalse();
        assertThat(decide(8, TeamStyle.SMAS, ballAtKicker(0.4, 0.0, 0)).kick()).isTrue();
    }

    @Test
    void pushesTowardsTheirGoalWhenLinedUp() {
        Command c = decide(8, TeamStyle.SMAS, Scene.of().ball(0.0, 0.0).robot(8, -0.12, 0.0, 0));
        assertThat(Math.cos(c.heading())).isGreaterThan(0.95);
        assertThat(c.speed()).isEqualTo(1.0);
        assertThat(c.kick()).isFalse();
    }

    @Test
    void inFrontOfTheBallSwingsRoundItInsteadOfPushingItBack() {
        // driver between the ball and their goal: it must not drive straight back through the ball
        Kinematics robot = new Kinematics(0.3, 0.02, Math.PI);
        double ballX = 0.0;
        double closest = Double.POSITIVE_INFINITY;
        PlayerBrain brain = new PlayerBrain(8, TeamStyle.SMAS, FuzzyRules.bundled());
        for (int tick = 0; tick < 60 && robot.x > ballX - 0.1; tick++) {
            Command c = brain.decide(Scene.of().ball(ballX, 0).tick(tick).robot(8, robot.x, robot.y, robot.heading).frame());
            robot.step(c);
            closest = Math.min(closest, Math.hypot(robot.x - ballX, robot.y));
        }
        assertThat(closest).isGreaterThan(0.08);
        assertThat(robot.x).isLessThan(ballX);
    }

    @Test
    void eastDriverAttacksTheWestGoal() {
        // east robot 13 (player 3) right behind the ball from the east, facing west, ball at its kicker
        Vec2 spot = new Vec2(-0.6, 0).plus(Vec2.polar(0.06, Math.PI));
        Command c = decide(13, TeamStyle.DMOD, Scene.of().ball(spot.x(), spot.y()).robot(13, -0.6, 0, Math.PI));
        assertThat(c.kick()).isTrue();
        assertThat(Math.cos(c.heading())).isLessThan(-0.95);
    }
}
