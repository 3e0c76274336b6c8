package org.smas.coach;

/**
 * The physics the coach plans with (ref/teambots/FACTS.md): a kick sends the ball off at 0.5 units/s, it slows
 * by 0.1 units/s² (a kick rolls 1.25 units in 5 s), and robots run at 0.3 units/s.
 */
final class PassPhysics {
    static final double KICK_SPEED = 0.5;
    static final double DECELERATION = 0.1;
    static final double ROBOT_SPEED = 0.3;
    /** How far a kicked ball rolls before it stops. */
    static final double MAX_ROLL = KICK_SPEED * KICK_SPEED / (2 * DECELERATION);

    private PassPhysics() {
    }

    /** Seconds a kicked ball needs to roll {@code s} units; infinite beyond where it stops. */
    static double ballTime(double s) {
        return ballTime(s, KICK_SPEED);
    }

    /** Seconds a ball rolling at {@code speed} needs to roll {@code s} units; infinite beyond where it stops. */
    static double ballTime(double s, double speed) {
        if (s > speed * speed / (2 * DECELERATION) + 1e-12) {
            return Double.POSITIVE_INFINITY;
        }
        double disc = speed * speed - 2 * DECELERATION * s;
        return (speed - Math.sqrt(Math.max(0, disc))) / DECELERATION;
    }
}
