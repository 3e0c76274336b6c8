package org.smas.sim.play;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;
import org.smas.protocol.GameState;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.SeenObject;
import org.smas.protocol.Side;
import org.smas.protocol.VisionFrame;
import org.smas.sim.testing.ChaserRoster;
import org.smas.sim.world.World;

class MatchDeterminismTest {

    @Test
    void framesAreFromTheWestPointOfViewWithHeadingsInRange() {
        MatchSetup setup = MatchSetup.of(1, 0.2, TeamKind.BASELINE, TeamKind.DMOD);
        Match match = new Match(setup, new ChaserRoster(setup));
        for (int i = 0; i < 200; i++) {
            VisionFrame f = match.frame();
            assertThat(f.tick()).isEqualTo(i);
            assertThat(f.tag()).isEqualTo(i);
            assertThat(f.state()).isEqualTo(GameState.RUNNING);
            assertThat(f.objects()).hasSize(11);
            assertThat(f.objects().get(0).id()).isEqualTo(ObjectIds.BALL);
            for (SeenObject o : f.objects()) {
                assertThat(o.flag()).isEqualTo(ObjectIds.flagOf(o.id()));
                assertThat(o.heading()).isGreaterThanOrEqualTo(0).isLessThan(2 * Math.PI);
            }
            match.playTick();
        }
    }

    @Test
    void matchEndsAtItsTimeLimit() {
        MatchSetup setup = new MatchSetup(1, 0.05, 25, TeamKind.BASELINE, TeamKind.DMOD, false);
        Match match = new Match(setup, new ChaserRoster(setup));
        match.playToEnd();
        assertThat(match.tick()).isEqualTo(120);
        assertThat(match.frame().state()).isEqualTo(GameState.ENDED);
    }

    @Test
    void kickOffFacesEachTeamTowardsTheOtherGoal() {
        MatchSetup setup = MatchSetup.of(1, 1, TeamKind.BASELINE, TeamKind.DMOD);
        VisionFrame f = new Match(setup, new ChaserRoster(setup)).frame();
        // goalies are player 0: ids 10 and 15
        assertThat(f.object(10).x()).isEqualTo(-1.2);
        assertThat(f.object(10).heading()).isEqualTo(0.0);
        assertThat(f.object(15).x()).isEqualTo(1.2);
        assertThat(f.object(15).heading()).isEqualTo(Math.PI);
        assertThat(f.object(6).x()).isEqualTo(-0.5);
    }

    @Test
    void theSeedTossesWhoKicksOffAndTheFormationsAreEachOthersMirrorImage() {
        boolean[] seen = new boolean[2];
        for (long seed = 1; seed <= 20; seed++) {
            MatchSetup setup = MatchSetup.of(seed, 1, TeamKind.BASELINE, TeamKind.DMOD);
            VisionFrame f = new Match(setup, new ChaserRoster(setup)).frame();
            Side kicking = new World(seed).toss();
            seen[kicking.ordinal()] = true;
            // the kicking team's driver (player 3: ids 8 and 13) stands next to the ball, the other's stands back
            int driver = kicking == Side.WEST ? 8 : 13;
            int receiver = kicking == Side.WEST ? 13 : 8;
            double sign = kicking == Side.WEST ? 1 : -1;
            assertThat(f.object(driver).x()).isEqualTo(sign * -0.15);
            assertThat(f.object(driver).y()).isEqualTo(0.0);
            assertThat(f.object(receiver).x()).isEqualTo(sign * 0.5);
            assertThat(f.object(receiver).y()).isEqualTo(sign * -0.25);
        }
        assertThat(seen).as("both sides kick off on some of the seeds").containsOnly(true);
    }
}
