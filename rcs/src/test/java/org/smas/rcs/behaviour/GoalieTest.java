package org.smas.rcs.behaviour;

import static org.assertj.core.api.Assertions.assertThat;

import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.DoubleRange;
import org.junit.jupiter.api.Test;
import org.smas.geom.Field;
import org.smas.protocol.Strategy;

class GoalieTest {

    @Property(tries = 200)
    void neverLeavesTheGoalWidthWhileGuarding(@ForAll @DoubleRange(min = -1.15, max = 1.3) double ballX,
                                              @ForAll @DoubleRange(min = -0.7, max = 0.7) double ballY,
                                              @ForAll @DoubleRange(min = -0.24, max = 0.24) double startY,
                                              @ForAll @DoubleRange(min = -3.2, max = 3.2) double startHeading) {
        PlayerBrain goalie = new PlayerBrain(10, TeamStyle.SMAS, FuzzyRules.bundled());
        assertThat(goalie.currentRole()).isEqualTo(Strategy.GOALIE);
        Kinematics robot = new Kinematics(-1.30, startY, startHeading);
        for (int tick = 0; tick < 120; tick++) {
            Command c = goalie.decide(Scene.of().ball(ballX, ballY).tick(tick)
                    .robot(10, robot.x, robot.y, robot.heading).frame());
            robot.step(c);
            assertThat(Math.abs(robot.y)).as("goalie y at tick %d", tick)
                    .isLessThanOrEqualTo(Field.GOAL_HALF_WIDTH);
        }
    }

    @Test
    void shufflesTowardsTheBallSide() {
        PlayerBrain goalie = new PlayerBrain(10, TeamStyle.SMAS, FuzzyRules.bundled());
        Kinematics robot = new Kinematics(-1.30, 0, 0);
        for (int tick = 0; tick < 80; tick++) {
            robot.step(goalie.decide(Scene.of().ball(-0.5, 0.5).tick(tick)
                    .robot(10, robot.x, robot.y, robot.heading).frame()));
        }
        assertThat(robot.y).isBetween(Goalie.GUARD_Y - Goalie.STOP, Goalie.GUARD_Y + Goalie.STOP);
    }

    @Test
    void standsStillWhenLevelWithTheBall() {
        PlayerBrain goalie = new PlayerBrain(10, TeamStyle.SMAS, FuzzyRules.bundled());
        Command c = goalie.decide(Scene.of().ball(-0.4, 0.1 + 0.1 * Goalie.STOP)
                .robot(10, -1.30, 0.1, Math.PI / 2).frame());
        assertThat(c.speed()).isZero();
    }

    @Test
    void returnsToGoalWhenOutOfTheGoalArea() {
        PlayerBrain goalie = new PlayerBrain(10, TeamStyle.SMAS, FuzzyRules.bundled());
        Command c = goalie.decide(Scene.of().ball(0.3, 0).robot(10, -0.9, 0.3, 0).frame());
        // heading back west-ish
        assertThat(Math.cos(c.heading())).isNegative();
        assertThat(c.speed()).isPositive();
    }

    /**
     * A ball against our end line beside the goal: our goalie keeps its post, where a ball pushed along the line
     * runs into it, instead of walking round the ball to clear it (and knocking it in); DMod's goalie still clears.
     */
    @Test
    void keepsItsPostAgainstABallOnTheEndLineBesideTheGoal() {
        double ballX = -Field.HALF_LENGTH + Field.BALL_RADIUS + 0.01;
        assertThat(Goalie.onLineBesideGoal(new org.smas.geom.Vec2(ballX, -0.4))).isTrue();
        assertThat(Goalie.onLineBesideGoal(new org.smas.geom.Vec2(ballX, -0.2))).as("in the mouth: clear").isFalse();
        PlayerBrain ours = new PlayerBrain(10, TeamStyle.SMAS, FuzzyRules.bundled());
        Kinematics robot = new Kinematics(-1.30, -0.1, Math.PI / 2);
        for (int tick = 0; tick < 80; tick++) {
            robot.step(ours.decide(Scene.of().ball(ballX, -0.4).tick(tick)
                    .robot(10, robot.x, robot.y, robot.heading).frame()));
        }
        assertThat(robot.x).isLessThan(-1.29);
        assertThat(robot.y).isBetween(-Goalie.GUARD_Y - Goalie.STOP, -Goalie.GUARD_Y + Goalie.STOP);
        PlayerBrain dmod = new PlayerBrain(15, TeamStyle.DMOD, FuzzyRules.bundled());
        Command clear = dmod.decide(Scene.of().ball(-ballX, 0.4).robot(15, 1.30, 0.1, 3 * Math.PI / 2).frame());
        assertThat(clear.speed()).as("DMod's goalie goes round the ball to clear it").isPositive();
    }

    @Test
    void eastGoalieGuardsTheEastGoal() {
        PlayerBrain goalie = new PlayerBrain(15, TeamStyle.DMOD, FuzzyRules.bundled());
        Kinematics robot = new Kinematics(1.30, 0, Math.PI);
        for (int tick = 0; tick < 80; tick++) {
            robot.step(goalie.decide(Scene.of().ball(0.5, -0.5).tick(tick)
                    .robot(15, robot.x, robot.y, robot.heading).frame()));
        }
        assertThat(robot.x).isGreaterThan(1.28);
        assertThat(robot.y).isBetween(-Goalie.GUARD_Y - Goalie.STOP, -Goalie.GUARD_Y + Goalie.STOP);
    }
}
