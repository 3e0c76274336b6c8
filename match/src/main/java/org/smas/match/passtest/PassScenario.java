package org.smas.match.passtest;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import org.smas.geom.Field;

/**
 * One seeded ball-passing test (the design's experiment): our carrier stands behind the ball facing the
 * receiver, the receiver waits {@code length} away ahead of the ball, one to three DMod-style opponents stand
 * at random distances from the lane between them, and their goalie keeps its goal as in a match. Everyone else
 * is parked out of play, frozen.
 *
 * @param opponents    x, y of each active field opponent (their goalie is not among them)
 * @param laneDistance distance from the lane (ball to receiver segment) of the nearest active opponent, their
 *                     goalie included
 */
public record PassScenario(int number, long seed, double ballX, double ballY, double bearing, double length,
                           List<double[]> opponents, double laneDistance) {

    static final double MIN_LENGTH = 0.3;
    static final double MAX_LENGTH = 0.9;
    /** Centre distance the carrier stands behind the ball. */
    static final double CARRIER_BEHIND = 1.6 * Field.ROBOT_RADIUS;
    /** Where their goalie stands: its kick-off place in its goal. */
    static final double GOALIE_X = 1.2;
    static final double GOALIE_Y = 0;

    public PassScenario {
        opponents = List.copyOf(opponents);
    }

    /** Scenario {@code number} of the series {@code seed}: the same pair always gives the same scenario. */
    public static PassScenario generate(long seed, int number) {
        SplittableRandom rng = new SplittableRandom(seed * 1_000_003L + number);
        while (true) {
            double bx = -0.4 + 0.7 * rng.nextDouble();
            double by = -0.45 + 0.9 * rng.nextDouble();
            double bearing = Math.toRadians(-60 + 120 * rng.nextDouble());
            double length = MIN_LENGTH + (MAX_LENGTH - MIN_LENGTH) * rng.nextDouble();
            double rx = bx + length * Math.cos(bearing), ry = by + length * Math.sin(bearing);
            if (Math.abs(ry) > Field.HALF_WIDTH - 0.12 || rx > Field.HALF_LENGTH - 0.25) {
                continue; // receiver off the field or on their goal line: draw again
            }
            int k = 1 + rng.nextInt(3);
            List<double[]> opp = new ArrayList<>();
            double nearest = segmentDistance(GOALIE_X, GOALIE_Y, bx, by, rx, ry);
            for (int i = 0; i < k; i++) {
                double f = 0.15 + 0.95 * rng.nextDouble();
                double off = (0.12 + 0.6 * rng.nextDouble()) * (rng.nextBoolean() ? 1 : -1);
                double ox = bx + f * length * Math.cos(bearing) - off * Math.sin(bearing);
                double oy = by + f * length * Math.sin(bearing) + off * Math.cos(bearing);
                ox = Math.max(-Field.HALF_LENGTH + 0.15, Math.min(Field.HALF_LENGTH - 0.15, ox));
                oy = Math.max(-Field.HALF_WIDTH + 0.1, Math.min(Field.HALF_WIDTH - 0.1, oy));
                opp.add(new double[] {ox, oy});
                nearest = Math.min(nearest, segmentDistance(ox, oy, bx, by, rx, ry));
            }
            return new PassScenario(number, seed, bx, by, bearing, length, opp, nearest);
        }
    }

    public double receiverX() {
        return ballX + length * Math.cos(bearing);
    }

    public double receiverY() {
        return ballY + length * Math.sin(bearing);
    }

    public double carrierX() {
        return ballX - CARRIER_BEHIND * Math.cos(bearing);
    }

    public double carrierY() {
        return ballY - CARRIER_BEHIND * Math.sin(bearing);
    }

    static double segmentDistance(double x, double y, double ax, double ay, double bx, double by) {
        double dx = bx - ax, dy = by - ay;
        double t = Math.max(0, Math.min(1, ((x - ax) * dx + (y - ay) * dy) / (dx * dx + dy * dy)));
        return Math.hypot(x - ax - t * dx, y - ay - t * dy);
    }
}
