package org.smas.teambots.host;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import EDU.gatech.cc.is.util.Vec2;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.smas.protocol.GameState;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.SeenObject;
import org.smas.protocol.VisionFrame;

/** The SocSmall view of a simulator robot: TeamBots 2.0e's sensors, caching and actuators. */
class HostedRobotTest {
    private final FieldView view = new FieldView();
    private final HostedRobot west2 = new HostedRobot(7, view, new TeamMessages(), 25);

    /** Robots on a row y = 0 at x = (id − 10)/10, ball at (0.5, 0.25); heading π/2 for all. */
    private void frame(long tick, int scoreWest) {
        List<SeenObject> objects = new ArrayList<>();
        objects.add(new SeenObject(ObjectIds.BALL, ObjectIds.FLAG_BALL, 0.5, 0.25, 0));
        for (int id = ObjectIds.WEST_FIRST; id <= ObjectIds.EAST_LAST; id++) {
            objects.add(new SeenObject(id, 1, (id - 10) / 10.0, 0, Math.PI / 2));
        }
        view.update(new VisionFrame(tick, scoreWest, 0, objects, tick, -1, GameState.RUNNING, true));
    }

    @Test
    void vectorsAreEgocentricInGlobalAxesAndEndOnTheRim() {
        frame(2, 0);
        assertThat(west2.getTime()).isEqualTo(50);
        Vec2 ball = west2.getBall(50);
        assertThat(ball.x).isCloseTo(0.8, within(1e-12));
        assertThat(ball.y).isEqualTo(0.25);
        Vec2[] mates = west2.getTeammates(50);
        assertThat(mates).hasSize(4);
        // ascending id without self: 6, 8, 9, 10
        assertThat(mates[0].x).isCloseTo(-0.1 + 0.06, within(1e-12));
        assertThat(mates[1].r).isCloseTo(0.1 - 0.06, within(1e-12));
        assertThat(west2.getOpponents(50)).hasSize(5).isSameAs(west2.getOpponents(50));
        assertThat(west2.getOurGoal(50).x).isCloseTo(-1.37 + 0.3, within(1e-12));
        assertThat(west2.getPlayerNumber(-1)).isEqualTo(2);
    }

    @Test
    void kinReadingsAtTimestampZeroSeeNobody() {
        frame(0, 0);
        assertThat(west2.getTeammates(0)).isEmpty();
        assertThat(west2.getOpponents(0)).isEmpty();
        assertThat(west2.getTeammates(-1)).hasSize(4);
    }

    @Test
    void justScoredIsSetForTheStepAfterTheGoal() {
        frame(1, 0);
        assertThat(west2.getJustScored(25)).isZero();
        frame(2, 1);
        assertThat(west2.getJustScored(50)).isEqualTo(1);
        frame(3, 1);
        assertThat(west2.getJustScored(75)).isZero();
    }

    @Test
    void commandsPersistExceptTheKickAndScaleWithTheBaseSpeed() {
        frame(1, 0);
        west2.setSteerHeading(25, -Math.PI / 2);
        west2.setSpeed(25, 2);
        west2.setBaseSpeed(0.15);
        west2.kick(25);
        assertThat(west2.command().heading()).isEqualTo(3 * Math.PI / 2);
        assertThat(west2.command().speed()).isCloseTo(0.5, within(1e-12));
        assertThat(west2.command().kick()).isTrue();
        west2.beginStep();
        assertThat(west2.command().kick()).isFalse();
        assertThat(west2.command().speed()).isCloseTo(0.5, within(1e-12));
    }

    @Test
    void canKickWhenTheBallIsOnTheKickerSpot() {
        List<SeenObject> objects = List.of(new SeenObject(ObjectIds.BALL, ObjectIds.FLAG_BALL, 0.0, 0.075, 0),
                new SeenObject(7, 1, 0, 0, Math.PI / 2));
        view.update(new VisionFrame(4, 0, 0, objects, 4, -1, GameState.RUNNING, true));
        assertThat(west2.canKick(100)).isTrue();
        view.update(new VisionFrame(5, 0, 0, List.of(objects.get(0), new SeenObject(7, 1, 0, 0, 0)), 5, -1,
                GameState.RUNNING, true));
        assertThat(west2.canKick(125)).isFalse();
    }
}
