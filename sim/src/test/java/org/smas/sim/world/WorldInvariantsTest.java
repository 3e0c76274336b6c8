package org.smas.sim.world;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.SplittableRandom;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import org.smas.geom.Field;

/** Whatever the robots are told, nobody overlaps and nobody leaves the field. */
class WorldInvariantsTest {

    @Property(tries = 40)
    void robotsNeverOverlapAndEverythingStaysOnTheField(@ForAll long seed) {
        World w = new World(seed);
        Referee ref = new Referee(WorldFixtures.DT);
        ref.openMatch(w);
        SplittableRandom commands = new SplittableRandom(seed ^ 0x5DEECE66DL);
        for (int tick = 0; tick < 1500; tick++) {
            if (tick % 10 == 0) {
                for (int i = 0; i < World.ROBOTS; i++) {
                    // half the robots chase the ball, the rest wander
                    double heading = i % 2 == 0
                            ? Math.atan2(w.ballY() - w.robotY(i), w.ballX() - w.robotX(i))
                            : commands.nextDouble(-10, 10);
                    w.command(i, heading, commands.nextDouble(-0.2, 1.2), commands.nextBoolean());
                }
            }
            w.step(WorldFixtures.DT);
            ref.judge(w);
            for (int i = 0; i < World.ROBOTS; i++) {
                assertThat(Math.abs(w.robotX(i))).isLessThanOrEqualTo(Field.HALF_LENGTH - SocSmall.RADIUS);
                assertThat(Math.abs(w.robotY(i))).isLessThanOrEqualTo(Field.HALF_WIDTH - SocSmall.RADIUS);
                assertThat(w.robotHeading(i)).isGreaterThanOrEqualTo(0).isLessThan(2 * Math.PI);
                for (int j = i + 1; j < World.ROBOTS; j++) {
                    double d = Math.hypot(w.robotX(i) - w.robotX(j), w.robotY(i) - w.robotY(j));
                    assertThat(d).as("robots %d and %d at tick %d", i, j, tick)
                            .isGreaterThan(2 * SocSmall.RADIUS - 1e-9);
                }
            }
            assertThat(Math.abs(w.ballY())).isLessThanOrEqualTo(Field.HALF_WIDTH - GolfBall.RADIUS + 1e-12);
            assertThat(Math.abs(w.ballX())).isLessThanOrEqualTo(Field.HALF_LENGTH);
        }
    }
}
