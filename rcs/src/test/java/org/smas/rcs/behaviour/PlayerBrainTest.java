package org.smas.rcs.behaviour;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.List;

import org.junit.jupiter.api.Test;
import org.smas.geom.Field;
import org.smas.protocol.GameState;
import org.smas.protocol.Strategy;
import org.smas.protocol.VisionFrame;

class PlayerBrainTest {

    private static PlayerBrain brain(int id, TeamStyle style) {
        return new PlayerBrain(id, style, FuzzyRules.bundled());
    }

    @Test
    void initialRolesFollowThePlayerNumber() {
        assertThat(brain(10, TeamStyle.SMAS).currentRole()).isEqualTo(Strategy.GOALIE);
        assertThat(brain(6, TeamStyle.SMAS).currentRole()).isEqualTo(Strategy.BACKUP);
        assertThat(brain(7, TeamStyle.SMAS).currentRole()).isEqualTo(Strategy.OFFSIDE);
        assertThat(brain(8, TeamStyle.SMAS).currentRole()).isEqualTo(Strategy.DRIVE_BALL);
        assertThat(brain(9, TeamStyle.SMAS).currentRole()).isEqualTo(Strategy.CENTER);
        assertThat(brain(15, TeamStyle.DMOD).currentRole()).isEqualTo(Strategy.GOALIE);
    }

    @Test
    void rejectsNonRobotIds() {
        assertThatThrownBy(() -> brain(5, TeamStyle.SMAS)).isInstanceOf(IllegalArgumentException.class);
    }

    @Test
    void goalieInstructionMakesMeGoalie() {
        PlayerBrain b = brain(6, TeamStyle.SMAS);
        b.instruct(Instructions.player(6, Strategy.GOALIE, 0));
        assertThat(b.currentRole()).isEqualTo(Strategy.GOALIE);
        // an instruction for somebody else leaves me alone
        b.instruct(Instructions.player(7, Strategy.BACKUP, 0));
        assertThat(b.currentRole()).isEqualTo(Strategy.GOALIE);
        b.instruct(Instructions.player(6, Strategy.BACKUP, 0));
        assertThat(b.currentRole()).isEqualTo(Strategy.BACKUP);
    }

    @Test
    void catchIsTemporaryAndFallsBackToTheStandingRole() {
        PlayerBrain b = brain(7, TeamStyle.SMAS);
        b.instruct(Instructions.pass(9, 7));
        assertThat(b.currentRole()).isEqualTo(Strategy.CATCH_PASS);
        VisionFrame f = Scene.of().ball(0.0, 0.0).robot(9, -0.1, 0, 0).robot(7, 0.8, 0.3, Math.PI).frame();
        for (int i = 0; i < Orders.CATCH_FRAMES; i++) {
            b.decide(f);
        }
        assertThat(b.currentRole()).isEqualTo(Strategy.OFFSIDE);
    }

    @Test
    void caughtBallEndsTheCatch() {
        PlayerBrain b = brain(7, TeamStyle.SMAS);
        b.instruct(Instructions.pass(9, 7));
        b.decide(Scene.of().ball(-0.05, 0.3).robot(9, -0.4, 0, 0).robot(7, 0.0, 0.3, Math.PI).frame());
        assertThat(b.currentRole()).isEqualTo(Strategy.OFFSIDE);
    }

    @Test
    void nearTheirGoalTheReceiverKeepsItsRole() {
        // a shot beats a pass there: the blocker keeps blocking until a ball actually rolls its way
        PlayerBrain told = brain(7, TeamStyle.SMAS);
        told.instruct(Instructions.pass(9, 7));
        PlayerBrain untold = brain(7, TeamStyle.SMAS);
        Scene s = Scene.of().ball(0.7, 0.2).robot(9, 0.6, 0.2, 0).robot(7, 1.0, 0.3, 0).robot(15, 1.28, 0, Math.PI);
        assertThat(told.decide(s.frame())).isEqualTo(untold.decide(s.frame()));
        assertThat(told.currentRole()).isEqualTo(Strategy.CATCH_PASS);
    }

    @Test
    void receiverMovesOntoThePredictedCorrectedPathAheadOfTheKick() {
        PlayerBrain b = brain(7, TeamStyle.SMAS);
        b.instruct(Instructions.pass(9, 7));
        // an opponent just above the ball→receiver line bends the pass downwards: the receiver follows
        Kinematics robot = new Kinematics(0.8, 0.0, Math.PI);
        Scene s = Scene.of();
        for (int tick = 0; tick < 60; tick++) {
            s = Scene.of().ball(0.0, 0.0).tick(tick).robot(9, -0.1, 0, 0).robot(7, robot.x, robot.y, robot.heading)
                    .robot(11, 0.2078, 0.1199, Math.PI).robot(12, 1.2, 0.6, 0).robot(13, 1.2, -0.6, 0)
                    .robot(14, -1.2, 0.6, 0).robot(15, -1.2, -0.6, 0);
            robot.step(b.decide(s.frame()));
        }
        assertThat(robot.y).isLessThan(-0.1);
        // it parks on the path predicted when the order came: the corrected bearing from the ball, at the
        // foot of the perpendicular from where it stood
        WorldView w = new WorldView(9);
        w.update(s.frame());
        double bearing = new PassAngleControl(FuzzyRules.bundled().passAngle())
                .passBearing(w, w.ballAbs(), new org.smas.geom.Vec2(0.8, 0.0));
        assertThat(bearing).isCloseTo(-0.3739, org.assertj.core.api.Assertions.within(0.0005));
        org.smas.geom.Vec2 meeting = org.smas.geom.Vec2.polar(0.8 * Math.cos(bearing), bearing);
        assertThat(Math.hypot(robot.x - meeting.x(), robot.y - meeting.y())).isLessThan(0.03);
    }

    @Test
    void aPassEndsWithTheKickAndARepeatedOrderDoesNotStartItAgain() {
        PlayerBrain passer = brain(9, TeamStyle.SMAS);
        passer.instruct(Instructions.pass(9, 7));
        // lined up behind the ball at the kicker, aimed at the receiver at (1, 0): kick
        Command kick = passer.decide(Scene.of().ball(0.0, 0.0).tick(1).robot(9, -0.06, 0, 0)
                .robot(7, 1.0, 0, Math.PI).frame());
        assertThat(kick.kick()).isTrue();
        // next frame the ball has left at kick speed
        passer.decide(Scene.of().ball(0.0125, 0.0).tick(2).robot(9, -0.06, 0, 0).robot(7, 1.0, 0, Math.PI).frame());
        assertThat(passer.currentRole()).isEqualTo(Strategy.CENTER);
        // the coach repeats its orders until it sees the catch: that is no new pass
        passer.instruct(Instructions.pass(9, 7));
        assertThat(passer.currentRole()).isEqualTo(Strategy.CENTER);
        // once it ends the pass (standing role), a new pass to the same receiver counts again
        passer.instruct(Instructions.player(9, Strategy.CENTER, 0));
        passer.instruct(Instructions.pass(9, 7));
        assertThat(passer.currentRole()).isEqualTo(Strategy.PASS);
    }

    @Test
    void aCalledOffPassIsNotKicked() {
        // lined up behind the ball at the kicker, aimed at the receiver at (1, 0): the pass kick, were it still on
        Scene lined = Scene.of().ball(0.0, 0.0).robot(9, -0.06, 0, 0).robot(7, 1.0, 0, Math.PI);
        PlayerBrain told = brain(9, TeamStyle.SMAS);
        told.instruct(Instructions.pass(9, 7));
        assertThat(told.decide(lined.tick(1).frame()).kick()).isTrue();
        assertThat(told.passKickTo()).isEqualTo(7);

        // the coach calls the pass off before the kick: back to my role (the pass order used to stand 60 frames)
        PlayerBrain roleBack = brain(9, TeamStyle.SMAS);
        roleBack.instruct(Instructions.pass(9, 7));
        roleBack.instruct(Instructions.player(9, Strategy.CENTER, 0));
        roleBack.decide(lined.tick(1).frame());
        assertThat(roleBack.currentRole()).isEqualTo(Strategy.CENTER);
        assertThat(roleBack.passKickTo()).isZero();

        // the team strategy none alone (how the coach ends a pass) calls it off too
        PlayerBrain teamNone = brain(9, TeamStyle.SMAS);
        teamNone.instruct(Instructions.pass(9, 7));
        teamNone.instruct(Instructions.team(Strategy.TEAM_NONE, 0));
        teamNone.decide(lined.tick(1).frame());
        assertThat(teamNone.currentRole()).isEqualTo(Strategy.CENTER);
        assertThat(teamNone.passKickTo()).isZero();

        // replaced by a pass to another receiver: the kick, if any, names the new one
        PlayerBrain replaced = brain(9, TeamStyle.SMAS);
        replaced.instruct(Instructions.pass(9, 7));
        replaced.instruct(Instructions.pass(9, 8));
        replaced.decide(lined.robot(8, 1.0, 0.05, Math.PI).tick(1).frame());
        assertThat(replaced.currentRole()).isEqualTo(Strategy.PASS);
        assertThat(replaced.passKickTo()).isIn(0, 8);
    }

    @Test
    void noPassIsKickedToAReceiverBesideTheBall() {
        // lined up behind the ball at the kicker, the receiver 0.25 ahead: the ball would hit whoever stands there
        PlayerBrain passer = brain(9, TeamStyle.SMAS);
        passer.instruct(Instructions.pass(9, 7));
        Scene near = Scene.of().ball(0.0, 0.0).robot(9, -0.06, 0, 0).robot(7, 0.25, 0, Math.PI);
        passer.decide(near.tick(1).frame());
        assertThat(passer.passKickTo()).isZero();
        assertThat(passer.currentRole()).isEqualTo(Strategy.CENTER);
        // 0.35 ahead it is a pass
        PlayerBrain far = brain(9, TeamStyle.SMAS);
        far.instruct(Instructions.pass(9, 7));
        assertThat(far.decide(near.robot(7, 0.35, 0, Math.PI).tick(1).frame()).kick()).isTrue();
        assertThat(far.passKickTo()).isEqualTo(7);
    }

    @Test
    void aPlannedPassIsKickedInShootingRangeToo() {
        // the coach plans outside shooting range; a few frames of dribbling later the ball is inside it: the passer
        // still kicks to the receiver (it used to fall back on driving the ball there, and the pass was never made)
        double bearing = Math.atan2(0.3, 0.75);
        Scene s = Scene.of().ball(0.45, 0.0).tick(1)
                .robot(9, 0.45 - 0.06 * Math.cos(bearing), -0.06 * Math.sin(bearing), bearing - BallControl.KICK_BIAS)
                .robot(7, 1.2, 0.3, Math.PI).robot(15, 1.3, 0.0, Math.PI);
        assertThat(Math.hypot(Field.HALF_LENGTH - 0.45, 0.0)).isLessThan(TeamStyle.SMAS.shootRange());
        PlayerBrain passer = brain(9, TeamStyle.SMAS);
        passer.instruct(Instructions.pass(9, 7));
        Command kick = passer.decide(s.frame());
        assertThat(passer.currentRole()).isEqualTo(Strategy.PASS);
        assertThat(kick.kick()).isTrue();
        assertThat(passer.passKickTo()).isEqualTo(7);
        // without the order the same robot does not shoot from there: the ball would miss the goal mouth
        assertThat(brain(9, TeamStyle.SMAS).decide(s.frame()).kick()).isFalse();
    }

    @Test
    void aGameSetUpAnewEndsEveryOrderAndThePassMadeInTheLastGameBlocksNothing() {
        PlayerBrain passer = brain(9, TeamStyle.SMAS);
        passer.instruct(Instructions.player(9, Strategy.GOALIE, 0));
        passer.instruct(Instructions.pass(9, 7));
        passer.instruct(Instructions.team(Strategy.TEAM_ASSIST, 8));
        Scene far = Scene.of().ball(0.5, 0.5).robot(9, -0.6, -0.4, 0).robot(7, 1.0, 0, Math.PI);
        // the pass order runs out unmade: the same pass would now be taken for the one already made
        for (int tick = 1; tick <= 61; tick++) {
            passer.decide(far.tick(tick).frame());
        }
        passer.instruct(Instructions.pass(9, 7));
        assertThat(passer.currentRole()).isEqualTo(Strategy.GOALIE);

        VisionFrame f = far.tick(62).frame();
        passer.decide(new VisionFrame(f.tag(), 0, 0, f.objects(), f.tick(), -1, GameState.WAITING, false));
        assertThat(passer.currentRole()).isEqualTo(Strategy.CENTER);
        assertThat(passer.assisting()).isZero();
        long orders = passer.passOrders();
        passer.instruct(Instructions.pass(9, 7));
        assertThat(passer.currentRole()).isEqualTo(Strategy.PASS);
        assertThat(passer.passOrders()).isEqualTo(orders + 1);
    }

    @Test
    void assistIsTeamWideButNotForTheReceiverNorTheGoalie() {
        PlayerBrain helper = brain(8, TeamStyle.SMAS);
        PlayerBrain receiver = brain(7, TeamStyle.SMAS);
        PlayerBrain goalie = brain(10, TeamStyle.SMAS);
        for (PlayerBrain b : List.of(helper, receiver, goalie)) {
            b.instruct(Instructions.team(Strategy.TEAM_ASSIST, 7));
        }
        assertThat(helper.assisting()).isEqualTo(7);
        assertThat(receiver.assisting()).isZero();
        helper.instruct(Instructions.team(Strategy.TEAM_NONE, 0));
        assertThat(helper.assisting()).isZero();
    }

    @Test
    void dmodIgnoresInstructions() {
        PlayerBrain b = brain(12, TeamStyle.DMOD);
        b.instruct(Instructions.player(12, Strategy.GOALIE, 0));
        assertThat(b.currentRole()).isEqualTo(Strategy.OFFSIDE);
    }

    @Test
    void standsStillUnlessTheGameRuns() {
        PlayerBrain b = brain(8, TeamStyle.SMAS);
        VisionFrame f = Scene.of().ball(0.0, 0.0).robot(8, -0.5, 0, 0).frame();
        VisionFrame paused = new VisionFrame(f.tag(), 0, 0, f.objects(), f.tick(), -1, GameState.PAUSED, false);
        assertThat(b.decide(paused).speed()).isZero();
        assertThat(b.decide(f).speed()).isPositive();
    }

    @Test
    void notInTheFrameMeansStop() {
        PlayerBrain b = brain(8, TeamStyle.SMAS);
        VisionFrame f = Scene.of().ball(0.0, 0.0).frame();
        VisionFrame without = new VisionFrame(1, 0, 0,
                f.objects().stream().filter(o -> o.id() != 8).toList(), 1, -1, GameState.RUNNING, false);
        assertThat(b.decide(without).speed()).isZero();
    }

    @Test
    void eastRobotsSeeTheFieldMirrored() {
        PlayerBrain east = brain(13, TeamStyle.SMAS);
        east.decide(Scene.of().ball(0.2, 0.1).robot(13, 0.5, 0.3, Math.PI).frame());
        WorldView w = east.view();
        assertThat(w.me().x()).isEqualTo(-0.5);
        assertThat(w.me().y()).isEqualTo(-0.3);
        assertThat(w.heading()).isCloseTo(0, org.assertj.core.api.Assertions.within(1e-12));
        assertThat(w.ball().x()).isCloseTo(0.3, org.assertj.core.api.Assertions.within(1e-12));
        assertThat(w.theirGoal().x()).isCloseTo(1.37 + 0.5, org.assertj.core.api.Assertions.within(1e-12));
    }

    @Test
    void eastAndWestDecideAsMirrorImages() {
        PlayerBrain west = brain(8, TeamStyle.SMAS);
        PlayerBrain east = brain(13, TeamStyle.SMAS);
        Scene s = Scene.of().ball(0.1, 0.2).robot(8, -0.4, -0.1, 0.3).robot(13, -0.2, 0.1, 2.0)
                .robot(9, 0.3, -0.3, 1.0);
        Command cw = west.decide(s.frame());
        Command ce = east.decide(s.mirroredFrame());
        assertThat(org.smas.geom.Angles.difference(ce.heading(), cw.heading() + Math.PI))
                .isCloseTo(0, org.assertj.core.api.Assertions.within(1e-9));
        assertThat(ce.speed()).isCloseTo(cw.speed(), org.assertj.core.api.Assertions.within(1e-12));
    }

    @Test
    void decisionsAreDeterministic() {
        PlayerBrain a = brain(9, TeamStyle.SMAS);
        PlayerBrain b = brain(9, TeamStyle.SMAS);
        for (int t = 0; t < 50; t++) {
            VisionFrame f = Scene.of().ball(0.01 * t, 0.2).tick(t).robot(9, -0.3, 0.1 - 0.002 * t, 0.1 * t)
                    .robot(11, 0.1, 0.1, 3.0).frame();
            assertThat(a.decide(f)).isEqualTo(b.decide(f));
        }
    }
}
