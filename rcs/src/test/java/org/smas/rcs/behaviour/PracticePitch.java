package org.smas.rcs.behaviour;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;

import org.smas.geom.Angles;
import org.smas.protocol.GameState;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.SeenObject;
import org.smas.protocol.VisionFrame;

/**
 * A small stand-in for the simulator, for checking that the behaviours play soccer: the TeamBots rules of
 * docs/DESIGN.md §3 (kinematic robots, dribbling, kick reach, rolling ball with wall bounces,
 * goals and kick-off, stuck-ball and shot-clock resets) at 25 ms ticks. Test code only.
 */
final class PracticePitch {
    static final double DT = 0.025;
    private static final double TOP = 0.30;
    private static final double TURN = Angles.TWO_PI * DT;
    private static final double R = 0.06;
    private static final double WALL_X = 1.37;
    private static final double WALL_Y = 0.7625;
    private static final double GOAL_Y = 0.25;
    private static final double KICK_SPEED = 0.5;
    private static final double DECEL = 0.1;
    private static final double[][] KICKOFF = {{1.2, 0}, {0.5, 0}, {0.15, 0.5}, {0.15, 0}, {0.15, -0.5}};
    private static final double[][] RECEIVING = {{1.2, 0}, {0.5, 0.25}, {0.15, 0.5}, {0.5, -0.25}, {0.15, -0.5}};

    private final PlayerBrain[] brains = new PlayerBrain[10];
    private final double[] x = new double[10];
    private final double[] y = new double[10];
    private final double[] h = new double[10];
    private final SplittableRandom random;
    private double bx;
    private double by;
    private double bvx;
    private double bvy;
    private double stuck = 1;
    private long tick;
    private long lastGoalTick;
    int west;
    int east;
    int kicks;
    int stuckResets;
    int shotClockResets;

    PracticePitch(TeamStyle westStyle, TeamStyle eastStyle, long seed) {
        random = new SplittableRandom(seed);
        for (int i = 0; i < 10; i++) {
            brains[i] = new PlayerBrain(i + ObjectIds.WEST_FIRST, i < 5 ? westStyle : eastStyle, FuzzyRules.bundled());
        }
        kickOff(true);
    }

    private void kickOff(boolean westKicks) {
        for (int i = 0; i < 10; i++) {
            int n = (i + ObjectIds.WEST_FIRST) % 5;
            boolean isWest = i < 5;
            double[] p = (isWest == westKicks ? KICKOFF : RECEIVING)[n];
            x[i] = isWest ? -p[0] : p[0];
            y[i] = p[1];
            h[i] = isWest ? 0 : Math.PI;
        }
        bx = 0;
        by = 0;
        bvx = 0;
        bvy = 0;
        stuck = 1;
        lastGoalTick = tick;
    }

    VisionFrame frame() {
        List<SeenObject> objects = new ArrayList<>(11);
        objects.add(new SeenObject(ObjectIds.BALL, ObjectIds.FLAG_BALL, bx, by, 0));
        for (int i = 0; i < 10; i++) {
            int id = i + ObjectIds.WEST_FIRST;
            objects.add(new SeenObject(id, ObjectIds.flagOf(id), x[i], y[i], Angles.positive(h[i])));
        }
        return new VisionFrame(tick, west, east, objects, tick, -1, GameState.RUNNING, false);
    }

    void step() {
        VisionFrame f = frame();
        Command[] c = new Command[10];
        for (int i = 0; i < 10; i++) {
            c[i] = brains[i].decide(f);
        }
        moveBall();
        for (int i = 0; i < 10; i++) {
            moveRobot(i, c[i]);
        }
        for (int i = 0; i < 10; i++) {
            if (c[i].kick()) {
                double kx = x[i] + R * Math.cos(h[i]);
                double ky = y[i] + R * Math.sin(h[i]);
                if (Math.hypot(bx - kx, by - ky) <= 0.02) {
                    double dir = h[i] + random.nextDouble() * 0.1;
                    bvx = KICK_SPEED * Math.cos(dir);
                    bvy = KICK_SPEED * Math.sin(dir);
                    kicks++;
                }
            }
        }
        tick++;
        if (tick - lastGoalTick > 60 / DT) {
            shotClockResets++;
            kickOffBallOnly();
        }
    }

    private void kickOffBallOnly() {
        bx = 0;
        by = 0;
        bvx = 0;
        bvy = 0;
        stuck = 1;
        lastGoalTick = tick;
    }

    private void moveBall() {
        double speed = Math.hypot(bvx, bvy);
        if (speed > 0) {
            double ns = Math.max(0, speed - DECEL * DT);
            bvx *= ns / speed;
            bvy *= ns / speed;
        }
        double nx = bx + bvx * DT;
        double ny = by + bvy * DT;
        for (int i = 0; i < 10; i++) {
            if (Math.hypot(nx - x[i], ny - y[i]) < R) {
                double n0 = (bx - x[i]);
                double n1 = (by - y[i]);
                double nl = Math.hypot(n0, n1);
                if (nl > 0) {
                    n0 /= nl;
                    n1 /= nl;
                    double d = bvx * n0 + bvy * n1;
                    if (d < 0) {
                        bvx -= 2 * d * n0;
                        bvy -= 2 * d * n1;
                    }
                }
                nx = bx;
                ny = by;
                break;
            }
        }
        if (Math.abs(ny) > WALL_Y - 0.02) {
            bvy = -bvy;
            ny = by;
        }
        if (Math.abs(nx) > WALL_X - 0.02 && Math.abs(ny) > GOAL_Y) {
            bvx = -bvx;
            nx = bx;
        }
        stuck = 0.95 * stuck + Math.hypot(nx - bx, ny - by);
        bx = nx;
        by = ny;
        if (bx > WALL_X) {
            west++;
            kickOff(false);
        } else if (bx < -WALL_X) {
            east++;
            kickOff(true);
        } else if (stuck < 0.005) {
            stuckResets++;
            bx = 0;
            by = 0;
            bvx = 0;
            bvy = 0;
            stuck = 1;
            lastGoalTick = tick;
        }
    }

    private void moveRobot(int i, Command c) {
        double turn = Angles.difference(c.heading(), h[i]);
        h[i] = Angles.normalize(h[i] + Math.max(-TURN, Math.min(TURN, turn)));
        double v = c.speed() * TOP;
        double nx = x[i] + v * Math.cos(h[i]) * DT;
        double ny = y[i] + v * Math.sin(h[i]) * DT;
        if (Math.abs(nx) > WALL_X - R) {
            nx = x[i];
        }
        if (Math.abs(ny) > WALL_Y - R) {
            ny = y[i];
        }
        for (int j = 0; j < 10; j++) {
            if (j != i && Math.hypot(nx - x[j], ny - y[j]) < 2 * R) {
                return;
            }
        }
        if (Math.hypot(nx - bx, ny - by) < R) {
            double dx = bx - nx;
            double dy = by - ny;
            double l = Math.hypot(dx, dy);
            double dir = (l == 0 ? h[i] : Math.atan2(dy, dx)) + random.nextDouble() * 0.1;
            bx = nx + R * Math.cos(dir);
            by = ny + R * Math.sin(dir);
            bvx = v * Math.cos(dir);
            bvy = v * Math.sin(dir);
        }
        x[i] = nx;
        y[i] = ny;
    }

    /** Puts a robot somewhere (for staged situations). */
    void place(int id, double px, double py, double heading) {
        int i = id - ObjectIds.WEST_FIRST;
        x[i] = px;
        y[i] = py;
        h[i] = heading;
    }

    void placeBall(double px, double py) {
        bx = px;
        by = py;
        bvx = 0;
        bvy = 0;
        stuck = 1;
    }

    PlayerBrain brain(int id) {
        return brains[id - ObjectIds.WEST_FIRST];
    }

    double ballX() {
        return bx;
    }

    double ballY() {
        return by;
    }

    double robotX(int id) {
        return x[id - ObjectIds.WEST_FIRST];
    }

    double robotY(int id) {
        return y[id - ObjectIds.WEST_FIRST];
    }

    void play(double seconds) {
        long n = Math.round(seconds / DT);
        for (long k = 0; k < n; k++) {
            step();
        }
    }
}
