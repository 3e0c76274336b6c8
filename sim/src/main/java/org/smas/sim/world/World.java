package org.smas.sim.world;

import java.util.SplittableRandom;
import org.smas.geom.Angles;
import org.smas.geom.Field;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.Side;

/**
 * The bodies of a match and how they move in one fixed step: ten SocSmall robots and a GolfBall on the
 * TeamBots field. Deterministic: no clock, the only randomness is the seeded ball noise, trigonometry through
 * {@link StrictMath}. Mutable and confined to one thread; the step allocates nothing.
 *
 * <p>Robots are addressed by index 0..9 (id − 6): west 6–10 first, then east 11–15.
 *
 * <p>One departure from TeamBots (decided): a move that would bring a robot too close to another robot or a
 * corner circle is not simply cancelled but slides along the obstacle (only the part of the move tangent to
 * it is kept, if that part is clear). Robots still never overlap and never push each other, but a scrum of
 * robots around a ball at rest no longer freezes the match for good.
 */
public final class World {
    public static final int ROBOTS = 10;

    /** Two robot centres never come closer than this. */
    private static final double ROBOT_GAP = SocSmall.RADIUS + SocSmall.CLEARANCE;
    private static final double ROBOT_GAP2 = ROBOT_GAP * ROBOT_GAP;
    private static final double CONTACT2 = GolfBall.ROBOT_CONTACT * GolfBall.ROBOT_CONTACT;
    /** A pushed ball is put a hair outside the contact distance so that rounding does not make it touch again. */
    private static final double PUSH_DISTANCE = GolfBall.ROBOT_CONTACT * (1 + 1e-9);
    /** A ball this close to two robots at once is squeezed between them. */
    private static final double PINCH_MARGIN = GolfBall.RADIUS / 2;
    private static final double PINCH2 = (GolfBall.ROBOT_CONTACT + PINCH_MARGIN) * (GolfBall.ROBOT_CONTACT + PINCH_MARGIN);
    private static final double KICK_REACH2 = SocSmall.KICK_SPOT_RADIUS * SocSmall.KICK_SPOT_RADIUS;
    private static final double ROBOT_LIMIT_X = Field.HALF_LENGTH - SocSmall.RADIUS;
    private static final double ROBOT_LIMIT_Y = Field.HALF_WIDTH - SocSmall.RADIUS;
    private static final double BALL_LIMIT_X = Field.HALF_LENGTH - GolfBall.RADIUS;
    private static final double BALL_LIMIT_Y = Field.HALF_WIDTH - GolfBall.RADIUS;

    private static final int NOBODY = -1;
    private static final int CORNER = -2;

    private final double[] x = new double[ROBOTS];
    private final double[] y = new double[ROBOTS];
    private final double[] heading = new double[ROBOTS];
    private final double[] wantHeading = new double[ROBOTS];
    private final double[] wantSpeed = new double[ROBOTS];
    private final boolean[] wantKick = new boolean[ROBOTS];
    /** The step's order of the robots: nearest the ball first (see {@link #orderByBall()}). */
    private final int[] order = new int[ROBOTS];
    private final double[] orderKey = new double[ROBOTS];

    private double ballX;
    private double ballY;
    private double ballVx;
    private double ballVy;

    private final SplittableRandom noise;

    private int touchedBy;
    private int kickedBy;
    private double ballTravel;

    /** A world with every body at the origin; place them (e.g. {@link KickOff#place}) before stepping. */
    public World(long seed) {
        this.noise = new SplittableRandom(seed);
    }

    public static int idOf(int index) {
        return ObjectIds.WEST_FIRST + index;
    }

    public static int indexOf(int robotId) {
        if (!ObjectIds.isRobot(robotId)) {
            throw new IllegalArgumentException("not a robot id: " + robotId);
        }
        return robotId - ObjectIds.WEST_FIRST;
    }

    /**
     * Sets a robot's command: desired heading (any angle; a non-finite one keeps the previous), speed fraction
     * (clipped to 0..1, non-finite = 0), kick.
     */
    public void command(int index, double desiredHeading, double speedFraction, boolean kick) {
        if (Double.isFinite(desiredHeading)) {
            wantHeading[index] = Angles.positive(desiredHeading);
        }
        // NaN fails every comparison: no speed
        wantSpeed[index] = speedFraction > 0 ? Math.min(speedFraction, 1) : 0;
        wantKick[index] = kick;
    }

    /** Puts a robot at rest at a position and heading; its command becomes "stand still facing there". */
    public void placeRobot(int index, double px, double py, double h) {
        x[index] = px;
        y[index] = py;
        heading[index] = Angles.positive(h);
        command(index, h, 0, false);
    }

    /** Puts the ball at rest at a position. */
    public void placeBall(double px, double py) {
        ballX = px;
        ballY = py;
        ballVx = 0;
        ballVy = 0;
    }

    /** A fair coin from the seeded stream: the side that kicks off first. */
    public Side toss() {
        return noise.nextBoolean() ? Side.WEST : Side.EAST;
    }

    /** Sets the ball's velocity (m/s). */
    public void setBallVelocity(double vx, double vy) {
        ballVx = vx;
        ballVy = vy;
    }

    /**
     * One step of {@code dt} seconds: the ball moves, then every robot in id order turns, moves, pushes the
     * ball and kicks (TeamBots order).
     */
    public void step(double dt) {
        touchedBy = 0;
        kickedBy = 0;
        double startX = ballX;
        double startY = ballY;
        orderByBall();
        moveBall(dt);
        for (int k = 0; k < ROBOTS; k++) {
            moveRobot(order[k], dt);
        }
        double dx = ballX - startX;
        double dy = ballY - startY;
        ballTravel = Math.sqrt(dx * dx + dy * dy);
    }

    /**
     * Orders the robots by their distance to the ball before the step, nearest first (ties by index). Every scan
     * of the step follows this order, and a distance is the same in the mirrored world.
     */
    private void orderByBall() {
        for (int i = 0; i < ROBOTS; i++) {
            double dx = x[i] - ballX;
            double dy = y[i] - ballY;
            double d = dx * dx + dy * dy;
            int k = i;
            // insertion sort: stable, no allocation
            while (k > 0 && orderKey[k - 1] > d) {
                orderKey[k] = orderKey[k - 1];
                order[k] = order[k - 1];
                k--;
            }
            orderKey[k] = d;
            order[k] = i;
        }
    }

    private void moveBall(double dt) {
        double speed = Math.sqrt(ballVx * ballVx + ballVy * ballVy);
        if (speed == 0) {
            return;
        }
        double ux = ballVx / speed;
        double uy = ballVy / speed;
        double dv = GolfBall.DECELERATION * dt;
        double travel;
        double newSpeed;
        if (speed > dv) {
            travel = (speed - dv / 2) * dt;
            newSpeed = speed - dv;
        } else {
            // stops within this step: exact distance of constant deceleration
            travel = speed * speed / (2 * GolfBall.DECELERATION);
            newSpeed = 0;
        }
        double nx = ballX + ux * travel;
        double ny = ballY + uy * travel;
        int blocker = robotHit(nx, ny, ux, uy);
        int pincher = blocker >= 0 ? pincher(blocker) : -1;
        if (pincher >= 0) {
            // squeezed between two robots: holds this step and squirts out sideways, on its own side of the
            // line between them (decided: a mirror would trap it there for good)
            double lx = x[pincher] - x[blocker];
            double ly = y[pincher] - y[blocker];
            double len = Math.sqrt(lx * lx + ly * ly);
            double side = lx * (ballY - y[blocker]) - ly * (ballX - x[blocker]) >= 0 ? 1 : -1;
            ux = -ly / len * side;
            uy = lx / len * side;
            touchedBy = idOf(blocker);
        } else if (blocker >= 0) {
            // holds this step and bounces off the robot
            double nnx = ballX - x[blocker];
            double nny = ballY - y[blocker];
            double len = Math.sqrt(nnx * nnx + nny * nny);
            if (len > 0) {
                double dot = (ux * nnx + uy * nny) / len;
                ux -= 2 * dot * nnx / len;
                uy -= 2 * dot * nny / len;
            } else {
                ux = -ux;
                uy = -uy;
            }
            touchedBy = idOf(blocker);
        } else if (CornerCircles.inside(nx, ny, 0)) {
            double nnx = ballX - CornerCircles.nearestCentreX(ballX);
            double nny = ballY - CornerCircles.nearestCentreY(ballY);
            double len = Math.sqrt(nnx * nnx + nny * nny);
            double dot = (ux * nnx + uy * nny) / len;
            if (dot < 0) {
                ux -= 2 * dot * nnx / len;
                uy -= 2 * dot * nny / len;
            }
        } else {
            if (ny > BALL_LIMIT_Y) {
                ny = 2 * BALL_LIMIT_Y - ny;
                uy = -uy;
            } else if (ny < -BALL_LIMIT_Y) {
                ny = -2 * BALL_LIMIT_Y - ny;
                uy = -uy;
            }
            // end walls only outside the goal mouth
            if (Math.abs(ny) >= Field.GOAL_HALF_WIDTH) {
                if (nx > BALL_LIMIT_X) {
                    nx = 2 * BALL_LIMIT_X - nx;
                    ux = -ux;
                } else if (nx < -BALL_LIMIT_X) {
                    nx = -2 * BALL_LIMIT_X - nx;
                    ux = -ux;
                }
            }
            ballX = nx;
            ballY = ny;
        }
        ballVx = ux * newSpeed;
        ballVy = uy * newSpeed;
    }

    /** Another robot than {@code blocker} the ball also touches (within the pinch margin), or −1. */
    private int pincher(int blocker) {
        for (int n = 0; n < ROBOTS; n++) {
            int k = order[n];
            if (k != blocker) {
                double dx = ballX - x[k];
                double dy = ballY - y[k];
                if (dx * dx + dy * dy < PINCH2) {
                    return k;
                }
            }
        }
        return -1;
    }

    /** Index of a robot the ball at (nx, ny) moving along (ux, uy) runs into, or −1. */
    private int robotHit(double nx, double ny, double ux, double uy) {
        for (int n = 0; n < ROBOTS; n++) {
            int j = order[n];
            double dx = nx - x[j];
            double dy = ny - y[j];
            if (dx * dx + dy * dy < CONTACT2 && ux * (ballX - x[j]) + uy * (ballY - y[j]) < 0) {
                return j;
            }
        }
        return -1;
    }

    private void moveRobot(int i, double dt) {
        double maxTurn = SocSmall.TURN_RATE * dt;
        double turn = Angles.difference(wantHeading[i], heading[i]);
        if (turn > maxTurn) {
            turn = maxTurn;
        } else if (turn < -maxTurn) {
            turn = -maxTurn;
        }
        double h = turn == 0 ? heading[i] : Angles.positive(heading[i] + turn);
        heading[i] = h;
        double c = StrictMath.cos(h);
        double s = StrictMath.sin(h);
        double px = x[i];
        double py = y[i];
        double nx = px;
        double ny = py;
        double intendedX = px;
        double intendedY = py;
        if (wantSpeed[i] > 0) {
            double d = wantSpeed[i] * SocSmall.TOP_SPEED * dt;
            nx = px + c * d;
            ny = py + s * d;
            intendedX = nx;
            intendedY = ny;
            // a wall stops the motion along its axis only: robots slide
            if (Math.abs(nx) > ROBOT_LIMIT_X) {
                nx = px;
            }
            if (Math.abs(ny) > ROBOT_LIMIT_Y) {
                ny = py;
            }
            int blocker = blocker(i, nx, ny);
            if (blocker != NOBODY) {
                // slide along the obstacle: keep only the part of the move tangent to it, else stay put
                double ox = blocker == CORNER ? CornerCircles.nearestCentreX(px) : x[blocker];
                double oy = blocker == CORNER ? CornerCircles.nearestCentreY(py) : y[blocker];
                double rx = px - ox;
                double ry = py - oy;
                double r2 = rx * rx + ry * ry;
                double mx = nx - px;
                double my = ny - py;
                double along = (mx * rx + my * ry) / r2;
                if (along < 0 && r2 > 0) {
                    nx = px + mx - along * rx;
                    ny = py + my - along * ry;
                }
                if (along >= 0 || r2 == 0 || Math.abs(nx) > ROBOT_LIMIT_X || Math.abs(ny) > ROBOT_LIMIT_Y
                        || blocker(i, nx, ny) != NOBODY) {
                    nx = px;
                    ny = py;
                }
            }
            x[i] = nx;
            y[i] = ny;
        }
        // TeamBots pushes from the intended position: a robot held up by another still shoves the ball on
        double bx = ballX - intendedX;
        double by = ballY - intendedY;
        if (bx * bx + by * by < CONTACT2) {
            // the ball takes the robot's commanded speed, even when the robot itself is held up
            push(i, intendedX, intendedY, bx, by, c, s, wantSpeed[i] * SocSmall.TOP_SPEED);
        }
        if (wantKick[i]) {
            double kx = ballX - (nx + c * SocSmall.KICK_SPOT_OFFSET);
            double ky = ballY - (ny + s * SocSmall.KICK_SPOT_OFFSET);
            if (kx * kx + ky * ky <= KICK_REACH2) {
                launch(c, s, SocSmall.KICK_SPEED);
                touchedBy = idOf(i);
                kickedBy = touchedBy;
            }
        }
    }

    /** Index of the first robot the centre (nx, ny) would come too close to, {@link #CORNER}, or {@link #NOBODY}. */
    private int blocker(int i, double nx, double ny) {
        for (int n = 0; n < ROBOTS; n++) {
            int j = order[n];
            if (j != i) {
                double dx = nx - x[j];
                double dy = ny - y[j];
                if (dx * dx + dy * dy < ROBOT_GAP2) {
                    return j;
                }
            }
        }
        return CornerCircles.inside(nx, ny, SocSmall.CLEARANCE) ? CORNER : NOBODY;
    }

    /** Dribbling: the ball is moved out to the robot's rim and takes its speed, pointing away from it. */
    private void push(int i, double rx, double ry, double bx, double by, double c, double s, double speed) {
        double len = Math.sqrt(bx * bx + by * by);
        double ux;
        double uy;
        if (len == 0) {
            ux = c;
            uy = s;
        } else {
            ux = bx / len;
            uy = by / len;
        }
        ballX = rx + ux * PUSH_DISTANCE;
        ballY = ry + uy * PUSH_DISTANCE;
        launch(ux, uy, speed);
        keepBallOffWalls();
        touchedBy = idOf(i);
    }

    /** Sets the ball moving along (ux, uy) turned by the seeded noise. */
    private void launch(double ux, double uy, double speed) {
        double a = noise.nextDouble() * GolfBall.NOISE_MAX;
        double c = StrictMath.cos(a);
        double s = StrictMath.sin(a);
        ballVx = (ux * c - uy * s) * speed;
        ballVy = (ux * s + uy * c) * speed;
    }

    /** A ball pushed against a wall stays on the field side of it and moves away from it. */
    private void keepBallOffWalls() {
        if (ballY > BALL_LIMIT_Y) {
            ballY = BALL_LIMIT_Y;
            ballVy = -Math.abs(ballVy);
        } else if (ballY < -BALL_LIMIT_Y) {
            ballY = -BALL_LIMIT_Y;
            ballVy = Math.abs(ballVy);
        }
        if (Math.abs(ballY) >= Field.GOAL_HALF_WIDTH) {
            if (ballX > BALL_LIMIT_X) {
                ballX = BALL_LIMIT_X;
                ballVx = -Math.abs(ballVx);
            } else if (ballX < -BALL_LIMIT_X) {
                ballX = -BALL_LIMIT_X;
                ballVx = Math.abs(ballVx);
            }
        }
    }

    public double robotX(int index) {
        return x[index];
    }

    public double robotY(int index) {
        return y[index];
    }

    /** Heading in [0, 2π). */
    public double robotHeading(int index) {
        return heading[index];
    }

    public double ballX() {
        return ballX;
    }

    public double ballY() {
        return ballY;
    }

    public double ballVx() {
        return ballVx;
    }

    public double ballVy() {
        return ballVy;
    }

    /** Id of the last robot that touched the ball (push, bounce or kick) during the last step, or 0. */
    public int touchedBy() {
        return touchedBy;
    }

    /** Id of the robot that kicked the ball during the last step, or 0. */
    public int kickedBy() {
        return kickedBy;
    }

    /** How far the ball got in the last step (start to end). */
    public double ballTravel() {
        return ballTravel;
    }
}
