package org.smas.rcs.behaviour;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;
import org.smas.geom.Vec2;

/** The worked pass example of DESIGN.md §6: ball (0,0), receiver (1,0), opponents 11 and 12. */
class PassAngleControlTest {
    private static final Vec2 BALL = Vec2.ZERO;
    private static final Vec2 RECEIVER = new Vec2(1.0, 0.0);

    private final PassAngleControl control = new PassAngleControl(FuzzyRules.bundled().passAngle());

    private static WorldView view(Scene s) {
        WorldView w = new WorldView(9);
        assertThat(w.update(s.frame())).isTrue();
        return w;
    }

    private static Scene worked() {
        return Scene.of().ball(0, 0)
                .robot(9, -0.1, 0, 0).robot(7, 1.0, 0, Math.PI)
                .robot(11, 0.2078, 0.1199, Math.PI).robot(12, 0.2699, -0.3217, Math.PI)
                // the other opponents are farther from the ball than the receiver: they must not count
                .robot(13, 1.3, 0.6, 0).robot(14, -0.9, 0.6, 0).robot(15, -1.1, 0.3, 0);
    }

    @Test
    void opponentAboveTheLineAloneTurnsThePassDown() {
        WorldView w = view(Scene.of().ball(0, 0).robot(9, -0.1, 0, 0).robot(7, 1.0, 0, 0)
                .robot(11, 0.2078, 0.1199, 0).robot(12, 1.2, -0.6, 0).robot(13, 1.2, 0.6, 0)
                .robot(14, -1.2, 0.6, 0).robot(15, -1.2, -0.6, 0));
        assertThat(control.correction(w, BALL, RECEIVER)).isCloseTo(-0.3739, within(0.0005));
    }

    @Test
    void opponentBelowTheLineAloneTurnsThePassUp() {
        WorldView w = view(Scene.of().ball(0, 0).robot(9, -0.1, 0, 0).robot(7, 1.0, 0, 0)
                .robot(12, 0.2699, -0.3217, 0).robot(11, 1.2, -0.6, 0).robot(13, 1.2, 0.6, 0)
                .robot(14, -1.2, 0.6, 0).robot(15, -1.2, -0.6, 0));
        assertThat(control.correction(w, BALL, RECEIVER)).isCloseTo(0.2155, within(0.0005));
    }

    @Test
    void equationThreeCombinesTheLargestPositiveAndTheMostNegativeCorrection() {
        assertThat(control.correction(view(worked()), BALL, RECEIVER)).isCloseTo(-0.1584, within(0.0005));
    }

    @Test
    void aimPointLiesOnTheCorrectedBearingAtTwoThirdsOfTheDistance() {
        Vec2 aim = control.aimPoint(view(worked()), BALL, RECEIVER);
        assertThat(aim.r()).isCloseTo(0.66, within(1e-9));
        assertThat(aim.t()).isCloseTo(-0.1584, within(0.0005));
    }

    @Test
    void opponentsFartherThanTheReceiverAreIgnored() {
        WorldView w = view(Scene.of().ball(0, 0).robot(9, -0.1, 0, 0).robot(7, 1.0, 0, 0)
                .robot(11, 1.1, 0.05, 0).robot(12, 1.2, -0.6, 0).robot(13, 1.2, 0.6, 0)
                .robot(14, -1.2, 0.6, 0).robot(15, -1.2, -0.6, 0));
        assertThat(control.correction(w, BALL, RECEIVER)).isZero();
    }

    @Test
    void passerLinesUpOnThePointBehindTheBallOnTheCorrectedLine() {
        PlayerBrain passer = new PlayerBrain(9, TeamStyle.SMAS, FuzzyRules.bundled());
        passer.instruct(Instructions.pass(9, 7));
        // close behind the ball, 20° off the corrected line: it goes to the point 1.8 R behind the ball on it
        Vec2 me = Vec2.polar(-0.2, -0.1584 + Math.toRadians(20));
        Command c = passer.decide(worked().robot(9, me.x(), me.y(), 0).frame());
        Vec2 behind = Vec2.polar(-BallControl.BEHIND, -0.1584);
        assertThat(passer.currentRole()).isEqualTo(org.smas.protocol.Strategy.PASS);
        assertThat(c.kick()).isFalse();
        assertThat(org.smas.geom.Angles.difference(c.heading(), behind.minus(me).t())).isCloseTo(0, within(1e-3));
    }

    @Test
    void passerFarFromTheBallKeepsDrivingItUntilThePassLinesUp() {
        PlayerBrain passer = new PlayerBrain(9, TeamStyle.SMAS, FuzzyRules.bundled());
        passer.instruct(Instructions.pass(9, 7));
        PlayerBrain driver = new PlayerBrain(9, TeamStyle.SMAS, FuzzyRules.bundled());
        // a driver's approach: the same command as a brain told to drive the ball
        driver.instruct(Instructions.player(9, org.smas.protocol.Strategy.DRIVE_BALL, 0));
        Scene s = worked().robot(9, -0.5, 0.25, 0);
        assertThat(passer.decide(s.frame())).isEqualTo(driver.decide(s.frame()));
        assertThat(passer.currentRole()).isEqualTo(org.smas.protocol.Strategy.PASS);
    }

    @Test
    void passerKicksOnlyAlongTheCorrectedBearing() {
        PlayerBrain aligned = new PlayerBrain(9, TeamStyle.SMAS, FuzzyRules.bundled());
        aligned.instruct(Instructions.pass(9, 7));
        Vec2 at = Vec2.polar(-0.06, -0.1584);
        Command kick = aligned.decide(worked().robot(9, at.x(), at.y(), -0.1584).frame());
        assertThat(kick.kick()).isTrue();

        // bent as far the other way from the direct line (the opponent's side): more than the pass tolerance off
        PlayerBrain mirrored = new PlayerBrain(9, TeamStyle.SMAS, FuzzyRules.bundled());
        mirrored.instruct(Instructions.pass(9, 7));
        Vec2 other = Vec2.polar(-0.06, 0.1584);
        Command noKick = mirrored.decide(worked().robot(9, other.x(), other.y(), 0.1584).frame());
        assertThat(noKick.kick()).isFalse();
    }
}
