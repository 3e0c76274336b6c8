package org.smas.coach.world;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import org.junit.jupiter.api.Test;
import org.smas.coach.Frames;
import org.smas.geom.Field;
import org.smas.protocol.Side;

class WorldModelTest {

    @Test
    void westSeesTheFrameAsItIs() {
        WorldModel w = new WorldModel(Side.WEST);
        w.update(Frames.frame().ball(0.1, 0.2).robot(6, -1.2, 0.3).robot(11, 0.5, -0.4).tag(7));
        assertThat(w.ourId(0)).isEqualTo(6);
        assertThat(w.ourX(0)).isEqualTo(-1.2);
        assertThat(w.ourY(0)).isEqualTo(0.3);
        assertThat(w.theirX(0)).isEqualTo(0.5);
        assertThat(w.ballX()).isEqualTo(0.1);
        assertThat(w.frameTag()).isEqualTo(7);
        assertThat(w.ourDistanceToOwnGoal(0)).isCloseTo(Math.hypot(Field.HALF_LENGTH - 1.2, 0.3),
                org.assertj.core.data.Offset.offset(1e-12));
    }

    @Test
    void eastMirrorsAndOwnsElevenToFifteen() {
        WorldModel w = new WorldModel(Side.EAST);
        w.update(Frames.frame().ball(0.1, 0.2).robot(6, -1.2, 0.3).robot(11, 0.5, -0.4).tag(1));
        assertThat(w.ourId(0)).isEqualTo(11);
        assertThat(w.ourX(0)).isEqualTo(-0.5);
        assertThat(w.ourY(0)).isEqualTo(0.4);
        assertThat(w.theirId(0)).isEqualTo(6);
        assertThat(w.theirX(0)).isEqualTo(1.2);
        assertThat(w.ballX()).isEqualTo(-0.1);
        assertThat(w.ballY()).isEqualTo(-0.2);
        assertThatThrownBy(() -> w.ourSlot(6)).isInstanceOf(IllegalArgumentException.class);
    }

    @Test
    void missingObjectsKeepTheirLastPosition() {
        WorldModel w = new WorldModel(Side.WEST);
        w.update(Frames.frame().ball(0.1, 0.2).robot(7, 0.3, 0.3).tag(1));
        w.update(Frames.frame().ball(0.2, 0.2).tag(2));
        assertThat(w.ourKnown(1)).isTrue();
        assertThat(w.ourX(1)).isEqualTo(0.3);
        assertThat(w.ourKnown(0)).isFalse();
        assertThat(w.frames()).isEqualTo(2);
    }

    @Test
    void ballControlGoesToTheStrictlyNearerTeam() {
        WorldModel w = new WorldModel(Side.WEST).placeBall(0, 0).placeOurs(6, 0.1, 0).placeTheirs(11, -0.2, 0);
        assertThat(w.weControlBall()).isTrue();
        w.placeTheirs(12, 0, 0.1);
        assertThat(w.weControlBall()).isFalse();
        assertThat(new WorldModel(Side.WEST).placeOurs(6, 0, 0).weControlBall()).isFalse();
    }
}
