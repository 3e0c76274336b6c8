package org.smas.rcs.behaviour;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.offset;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;
import org.smas.geom.Field;
import org.smas.geom.Vec2;
import org.smas.protocol.Strategy;

/** Where the positional roles go, checked by moving the robot with the simulator's kinematics. */
class RolePositionsTest {

    /** Runs a brain for {@code ticks} on a fixed situation, moving only its own robot. */
    private static Kinematics run(PlayerBrain brain, Scene s, Kinematics robot, int ticks) {
        for (int t = 0; t < ticks; t++) {
            if (brain.assisting() != 0 && t % 40 == 0) {
                // the coach renews the team strategy while its pass is on
                brain.instruct(Instructions.team(Strategy.TEAM_ASSIST, brain.assisting()));
            }
            robot.step(brain.decide(s.tick(t).robot(brain.robotId(), robot.x, robot.y, robot.heading).frame()));
        }
        return robot;
    }

    @Test
    void backupHoldsBehindTheBallOnTheLineFromTheirGoal() {
        PlayerBrain backup = new PlayerBrain(6, TeamStyle.SMAS, FuzzyRules.bundled());
        // a teammate (8) is nearer the ball, so the backup holds
        Scene s = Scene.of().ball(0.2, 0.2).robot(8, 0.15, 0.2, 0);
        Kinematics r = run(backup, s, new Kinematics(-0.6, -0.2, 0), 160);
        double dx = 0.2 - Field.HALF_LENGTH;
        double len = Math.hypot(dx, 0.2);
        double hx = 0.2 + dx / len * Backup.HOLD_BEHIND;
        double hy = 0.2 + 0.2 / len * Backup.HOLD_BEHIND;
        assertThat(Math.hypot(r.x - hx, r.y - hy)).isLessThan(0.03);
    }

    /** Told to sweep, the same player stands goal-side of the ball on its line to our goal, not behind it. */
    @Test
    void sweeperWaitsGoalSideOfTheBallOnItsLineToOurGoal() {
        PlayerBrain sweeper = new PlayerBrain(6, TeamStyle.SMAS, FuzzyRules.bundled());
        sweeper.instruct(Instructions.player(6, Strategy.SWEEPER, 0));
        Scene s = Scene.of().ball(0.0, 0.2).robot(8, -0.05, 0.2, 0);
        Kinematics r = run(sweeper, s, new Kinematics(0.2, -0.3, 0), 200);
        double dx = -Field.HALF_LENGTH, dy = -0.2, len = Math.hypot(dx, dy);
        double wx = dx / len * Sweeper.DISTANCE, wy = 0.2 + dy / len * Sweeper.DISTANCE;
        assertThat(Math.hypot(r.x - wx, r.y - wy)).isLessThan(0.03);
        assertThat(sweeper.currentRole()).isEqualTo(Strategy.SWEEPER);
    }

    /** With the ball deep in their half the sweeper does not follow it up: it holds in our half, goal-side of it. */
    @Test
    void sweeperHoldsInOurHalfWhileTheBallIsDeepInTheirs() {
        PlayerBrain sweeper = new PlayerBrain(6, TeamStyle.SMAS, FuzzyRules.bundled());
        sweeper.instruct(Instructions.player(6, Strategy.SWEEPER, 0));
        Scene s = Scene.of().ball(0.9, 0.3).robot(8, 0.85, 0.3, 0);
        Kinematics r = run(sweeper, s, new Kinematics(0.1, -0.3, 0), 200);
        assertThat(r.x).isCloseTo(Sweeper.MAX_X, offset(0.03));
        assertThat(r.y).isBetween(0.0, 0.3);
    }

    /**
     * The sweeper's spot is out of the goal area and in our half wherever the ball is; with the ball outside the goal
     * area, nearer our goal than the ball; with room and the ball in our half, exactly its distance from the ball;
     * with the ball well up, at its furthest x.
     */
    @Test
    void sweeperSpotIsGoalSideWithinReachAndOutOfTheGoalArea() {
        Vec2 goal = Field.WEST_GOAL;
        Sweeper sweeper = new Sweeper(null, null); // spot() is geometry only
        for (double x = -1.3; x <= 1.3; x += 0.1) {
            for (double y = -0.7; y <= 0.7; y += 0.1) {
                Vec2 ball = new Vec2(x, y);
                Vec2 spot = sweeper.spot(ball);
                assertThat(spot.x()).as("ball %s", ball).isBetween(Sweeper.DEEPEST_X, Sweeper.MAX_X);
                if (x >= Sweeper.MAX_X + Sweeper.DISTANCE) {
                    assertThat(spot.x()).as("ball %s", ball).isEqualTo(Sweeper.MAX_X);
                }
                if (x >= Sweeper.DEEPEST_X) {
                    assertThat(spot.distance(goal)).as("ball %s", ball).isLessThanOrEqualTo(ball.distance(goal) + 1e-9);
                }
                if (x >= Sweeper.DEEPEST_X + Sweeper.DISTANCE && x <= Sweeper.MAX_X) {
                    assertThat(spot.distance(ball)).as("ball %s", ball).isCloseTo(Sweeper.DISTANCE,
                            offset(1e-9));
                }
            }
        }
    }

    /** Told to play forward, player 4 leads the attack just ahead of the ball on the ball's line, not behind it. */
    @Test
    void forwardWaitsJustAheadOfTheBallOnItsLine() {
        PlayerBrain forward = new PlayerBrain(9, TeamStyle.SMAS, FuzzyRules.bundled());
        forward.instruct(Instructions.player(9, Strategy.FORWARD, 0));
        Scene s = Scene.of().ball(-0.1, 0.3).robot(8, -0.16, 0.3, 0);
        Kinematics r = run(forward, s, new Kinematics(-0.5, -0.4, 0), 200);
        assertThat(Math.hypot(r.x - (-0.1 + Forward.AHEAD), r.y - 0.3)).isLessThan(0.03);
        assertThat(forward.currentRole()).isEqualTo(Strategy.FORWARD);
    }

    /** The forward's spot is ahead of the ball by its distance wherever there is room, and inside its x range. */
    @Test
    void forwardSpotIsAheadOfTheBallWithinItsRange() {
        Forward forward = new Forward(null, null); // spot() is geometry only
        for (double x = -1.3; x <= 1.3; x += 0.1) {
            for (double y = -0.7; y <= 0.7; y += 0.1) {
                Vec2 ball = new Vec2(x, y);
                Vec2 spot = forward.spot(ball);
                assertThat(spot.x()).as("ball %s", ball).isBetween(Forward.MIN_X, Forward.MAX_X);
                assertThat(spot.y()).as("ball %s", ball).isCloseTo(y, offset(1e-12));
                if (x + Forward.AHEAD >= Forward.MIN_X && x + Forward.AHEAD <= Forward.MAX_X) {
                    assertThat(spot.x() - x).as("ball %s", ball).isCloseTo(Forward.AHEAD,
                            offset(1e-9));
                }
            }
        }
    }

    @Test
    void offsideParksBesideTheirGoalieOnTheBallSide() {
        PlayerBrain blocker = new PlayerBrain(7, TeamStyle.SMAS, FuzzyRules.bundled());
        Scene s = Scene.of().ball(0.3, 0.4).robot(15, 1.28, 0.0, Math.PI);
        Kinematics r = run(blocker, s, new Kinematics(0.15, 0.5, 0), 240);
        assertThat(r.x).isGreaterThan(1.2);
        assertThat(r.y).isBetween(Offside.BESIDE - 0.03, Offside.BESIDE + 0.03);
    }

    @Test
    void centerWaitsOnTheFarSideOfTheBall() {
        PlayerBrain center = new PlayerBrain(9, TeamStyle.SMAS, FuzzyRules.bundled());
        Scene s = Scene.of().ball(0.2, 0.4).robot(8, 0.15, 0.4, 0);
        Kinematics r = run(center, s, new Kinematics(-0.15, -0.5, 0), 200);
        assertThat(r.y).isCloseTo(-0.2, within(0.03));
        assertThat(r.x).isCloseTo(0.2 - Center.BEHIND_BALL, within(0.03));
    }

    @Test
    void assistScreensTheThreatOrGetsOpenAhead() {
        // receiver 7 at (0.6, 0.3), its nearest opponent 12 at (0.9, 0.5); carrier 8 on the ball
        Scene s = Scene.of().ball(-0.2, 0.0).robot(8, -0.27, 0.0, 0).robot(7, 0.6, 0.3, 0)
                .robot(12, 0.9, 0.5, Math.PI).robot(10, -1.3, 0, 0).robot(6, -0.8, 0, 0);
        PlayerBrain near = new PlayerBrain(9, TeamStyle.SMAS, FuzzyRules.bundled());
        near.instruct(Instructions.team(Strategy.TEAM_ASSIST, 7));
        Kinematics screen = run(near, s.robot(11, 1.3, -0.6, 0), new Kinematics(0.9, 0.1, 0), 120);
        // between the threat and the receiver, just off the threat
        double gap = Math.hypot(screen.x - 0.9, screen.y - 0.5);
        assertThat(gap).isBetween(2 * Field.ROBOT_RADIUS, Assist.SCREEN_GAP + 0.03);
        assertThat(screen.x).isLessThan(0.9);
        assertThat(screen.y).isLessThan(0.5);

        PlayerBrain far = new PlayerBrain(9, TeamStyle.SMAS, FuzzyRules.bundled());
        far.instruct(Instructions.team(Strategy.TEAM_ASSIST, 7));
        // now teammate 6 is nearer the threat, so 9 supports: ahead of the receiver on the far side
        Scene s2 = Scene.of().ball(-0.2, 0.0).robot(8, -0.27, 0.0, 0).robot(7, 0.6, 0.3, 0)
                .robot(12, 0.9, 0.5, Math.PI).robot(10, -1.3, 0, 0).robot(6, 0.8, 0.7, 0).robot(11, 1.3, -0.6, 0);
        Kinematics support = run(far, s2, new Kinematics(0.0, -0.3, 0), 200);
        assertThat(support.x).isCloseTo(0.6 + Assist.SUPPORT_AHEAD, within(0.04));
        assertThat(support.y).isCloseTo(-Assist.SUPPORT_Y, within(0.04));
    }

    @Test
    void backupAndGoalieStayHomeWhenAssistIsCalled() {
        PlayerBrain backup = new PlayerBrain(6, TeamStyle.SMAS, FuzzyRules.bundled());
        PlayerBrain told = new PlayerBrain(6, TeamStyle.SMAS, FuzzyRules.bundled());
        told.instruct(Instructions.team(Strategy.TEAM_ASSIST, 7));
        Scene s = Scene.of().ball(0.2, 0.2).robot(8, 0.15, 0.2, 0).robot(6, -0.5, 0, 0);
        assertThat(told.decide(s.frame())).isEqualTo(backup.decide(s.frame()));
    }
}
