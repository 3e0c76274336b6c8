package org.smas.sim.world;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.SplittableRandom;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import org.junit.jupiter.api.Test;
import org.smas.geom.Angles;
import org.smas.geom.Field;
import org.smas.protocol.Side;

/**
 * The field is the same for both teams: a world turned through the centre (x → −x, y → −y, heading + π, each
 * west robot swapped with the east robot of its player number) steps to the turned world. Headings turned by
 * π are not exact in floating point, so positions agree to a tolerance rather than bit for bit.
 */
class WorldMirrorTest {

    private static final double TOLERANCE = 1e-9;
    private static final int STEPS = 40;

    /** A scrum round the ball, with random commands held for {@link #STEPS} steps. */
    @Property(tries = 300)
    void aMirroredWorldStepsToTheMirroredWorld(@ForAll long seed) {
        stepSideBySide(Scene.scrum(new SplittableRandom(seed)), seed);
    }

    @Test
    void twoRobotsRacingForTheSameSpotGetThereAlikeOnEitherSide() {
        // a west and an east robot head for the same spot by the ball; turned round, the same must happen
        Scene scene = Scene.empty();
        scene.ball(0.3, 0.1, 0, 0);
        scene.robot(0, 0.15, 0.1, 0, 0, 1);
        scene.robot(7, 0.3 + 0.1, 0.1 + 0.2, 0, -Math.PI / 2, 1);
        stepSideBySide(scene, 3);
    }

    @Test
    void theKickOffFormationsOfTheTwoSidesAreEachOthersMirrorImage() {
        World west = new World(1);
        World east = new World(1);
        KickOff.place(west, Side.WEST);
        KickOff.place(east, Side.EAST);
        for (int i = 0; i < World.ROBOTS; i++) {
            int m = Scene.counterpart(i);
            assertThat(east.robotX(m)).isEqualTo(-west.robotX(i));
            assertThat(east.robotY(m)).isEqualTo(-west.robotY(i));
            assertThat(east.robotHeading(m)).isEqualTo(Angles.positive(west.robotHeading(i) + Math.PI));
        }
    }

    @Test
    void theSeedTossesForTheOpeningKickOff() {
        int westFirst = 0;
        for (long seed = 1; seed <= 200; seed++) {
            World w = new World(seed);
            Referee ref = new Referee(WorldFixtures.DT);
            ref.openMatch(w);
            // the kicking team's player 1 stands at y = 0, the receiving team's at y = ±0.25
            int westPlayer1 = World.indexOf(6);
            if (w.robotY(westPlayer1) == 0) {
                westFirst++;
            }
        }
        assertThat(westFirst).isBetween(80, 120);
    }

    /** Steps the scene and its mirror image with the same seed, checking after every step. */
    private static void stepSideBySide(Scene scene, long seed) {
        World world = scene.build(seed, false);
        World turned = scene.build(seed, true);
        for (int step = 0; step < STEPS; step++) {
            world.step(WorldFixtures.DT);
            turned.step(WorldFixtures.DT);
            assertMirrored(world, turned, step);
        }
    }

    private static void assertMirrored(World world, World turned, int step) {
        String at = "step " + step;
        assertThat(turned.ballX()).as(at).isCloseTo(-world.ballX(), within(TOLERANCE));
        assertThat(turned.ballY()).as(at).isCloseTo(-world.ballY(), within(TOLERANCE));
        assertThat(turned.ballVx()).as(at).isCloseTo(-world.ballVx(), within(TOLERANCE));
        assertThat(turned.ballVy()).as(at).isCloseTo(-world.ballVy(), within(TOLERANCE));
        assertThat(turned.touchedBy()).as(at).isEqualTo(Scene.counterpartId(world.touchedBy()));
        assertThat(turned.kickedBy()).as(at).isEqualTo(Scene.counterpartId(world.kickedBy()));
        for (int i = 0; i < World.ROBOTS; i++) {
            int m = Scene.counterpart(i);
            String robot = at + ", robot " + World.idOf(i);
            assertThat(turned.robotX(m)).as(robot).isCloseTo(-world.robotX(i), within(TOLERANCE));
            assertThat(turned.robotY(m)).as(robot).isCloseTo(-world.robotY(i), within(TOLERANCE));
            assertThat(Angles.difference(turned.robotHeading(m), world.robotHeading(i) + Math.PI)).as(robot)
                    .isCloseTo(0, within(TOLERANCE));
        }
    }

    /** Bodies and commands, placed as given or turned through the centre. */
    private static final class Scene {
        private static final double GAP = 2 * SocSmall.RADIUS + 1e-6;
        private final double[][] robots = new double[World.ROBOTS][];
        private final double[] ball = new double[4];

        static Scene empty() {
            Scene s = new Scene();
            // out of play along both side walls, each robot facing the ball's half it defends
            for (int i = 0; i < World.ROBOTS; i++) {
                double side = i < World.ROBOTS / 2 ? -1 : 1;
                s.robot(i, side * (0.3 + 0.2 * (i % 5)), side * 0.69, 0, 0, 0);
            }
            return s;
        }

        /** Four robots near the ball, the others anywhere; nobody overlaps or stands in a corner. */
        static Scene scrum(SplittableRandom r) {
            Scene s = new Scene();
            double bx = r.nextDouble(-1.2, 1.2);
            double by = r.nextDouble(-0.6, 0.6);
            double speed = r.nextDouble() < 0.5 ? 0 : r.nextDouble(0, 0.6);
            double dir = r.nextDouble(0, 2 * Math.PI);
            s.ball(bx, by, speed * StrictMath.cos(dir), speed * StrictMath.sin(dir));
            for (int i = 0; i < World.ROBOTS; i++) {
                boolean near = r.nextInt(World.ROBOTS) < 4;
                double px;
                double py;
                do {
                    px = near ? bx + r.nextDouble(-0.25, 0.25) : r.nextDouble(-1.3, 1.3);
                    py = near ? by + r.nextDouble(-0.25, 0.25) : r.nextDouble(-0.7, 0.7);
                } while (!s.free(i, px, py));
                double heading = r.nextDouble(0, 2 * Math.PI);
                double toBall = StrictMath.atan2(by - py, bx - px);
                double want = r.nextBoolean() ? toBall : r.nextDouble(-10, 10);
                s.robot(i, px, py, heading, want, r.nextDouble(-0.2, 1.2));
                s.robots[i][5] = r.nextBoolean() ? 1 : 0;
            }
            return s;
        }

        void ball(double px, double py, double vx, double vy) {
            ball[0] = px;
            ball[1] = py;
            ball[2] = vx;
            ball[3] = vy;
        }

        void robot(int i, double px, double py, double heading, double want, double speed) {
            robots[i] = new double[] {px, py, heading, want, speed, 0};
        }

        private boolean free(int i, double px, double py) {
            double limitX = Field.HALF_LENGTH - SocSmall.RADIUS;
            double limitY = Field.HALF_WIDTH - SocSmall.RADIUS;
            if (Math.abs(px) > limitX || Math.abs(py) > limitY || CornerCircles.inside(px, py, SocSmall.CLEARANCE)) {
                return false;
            }
            for (int j = 0; j < i; j++) {
                if (Math.hypot(px - robots[j][0], py - robots[j][1]) < GAP) {
                    return false;
                }
            }
            return true;
        }

        World build(long seed, boolean turned) {
            double sign = turned ? -1 : 1;
            double turn = turned ? Math.PI : 0;
            World w = new World(seed);
            for (int i = 0; i < World.ROBOTS; i++) {
                double[] r = robots[i];
                int at = turned ? counterpart(i) : i;
                w.placeRobot(at, sign * r[0], sign * r[1], r[2] + turn);
                w.command(at, r[3] + turn, r[4], r[5] != 0);
            }
            w.placeBall(sign * ball[0], sign * ball[1]);
            w.setBallVelocity(sign * ball[2], sign * ball[3]);
            return w;
        }

        /** The index of the robot of the same player number on the other team. */
        static int counterpart(int index) {
            return (index + World.ROBOTS / 2) % World.ROBOTS;
        }

        static int counterpartId(int robotId) {
            return robotId == 0 ? 0 : World.idOf(counterpart(World.indexOf(robotId)));
        }
    }
}
