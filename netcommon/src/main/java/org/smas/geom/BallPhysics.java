package org.smas.geom;

/**
 * How the ball and the robots move, for planning (DESIGN.md §3.3–3.4): a kick sends the ball off at
 * 0.5 units/s, it slows by 0.1 units/s² (a kick rolls 1.25 units in 5 s), and robots run at 0.3 units/s.
 * The coach rates passes with it; a receiver meets a rolling ball with it.
 */
public final class BallPhysics {
    public static final double KICK_SPEED = 0.5;
    public static final double DECELERATION = 0.1;
    public static final double ROBOT_SPEED = 0.3;
    /**
     * Without a goal or another restart for this long the ball is put back at the centre (DESIGN.md §3.4: the shot
     * clock): the simulator's referee calls it, the coach plans for it.
     */
    public static final double SHOT_CLOCK_SECONDS = 60;
    /** A robot touches the ball when their centres are this close. */
    public static final double TOUCH = Field.ROBOT_RADIUS + Field.BALL_RADIUS;

    private BallPhysics() {
    }

    /** How far a ball rolling at {@code speed} goes before it stops. */
    public static double stopDistance(double speed) {
        return speed * speed / (2 * DECELERATION);
    }

    /** Seconds a robot running straight at top speed needs to touch a ball whose centre is this far from its own. */
    public static double touchSeconds(double centreDistance) {
        return Math.max(0, centreDistance - TOUCH) / ROBOT_SPEED;
    }

    /** Seconds a kicked ball needs to roll {@code s} units; infinite beyond where it stops. */
    public static double ballTime(double s) {
        return ballTime(s, KICK_SPEED);
    }

    /** Seconds a ball rolling at {@code speed} needs to roll {@code s} units; infinite beyond where it stops. */
    public static double ballTime(double s, double speed) {
        if (s > stopDistance(speed) + 1e-12) {
            return Double.POSITIVE_INFINITY;
        }
        double disc = speed * speed - 2 * DECELERATION * s;
        return (speed - Math.sqrt(Math.max(0, disc))) / DECELERATION;
    }
}
