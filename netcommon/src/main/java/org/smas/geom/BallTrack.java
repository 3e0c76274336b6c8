package org.smas.geom;

/**
 * The ball's velocity from successive vision frames (the vision system has no velocity sensor): the position
 * difference over the ticks between the frames. A jump too large to be rolling is a restart (kick-off, reset), and
 * gives zero. One instance per observer (a robot's view, the coach's world model); not thread-safe.
 */
public final class BallTrack {
    /** Seconds per vision frame, also used when a frame carries no tick. */
    public static final double FRAME_SECONDS = 0.025;
    /** A ball faster than this (units/s) was kicked: no dribble pushes it faster than a robot runs (0.3). */
    public static final double KICKED_SPEED = 0.38;
    /** A ball jump larger than this between frames is a restart, not motion. */
    static final double RESTART_JUMP = 0.15;

    private boolean havePrevious;
    private double previousX;
    private double previousY;
    private long previousTick = -1;
    private double vx;
    private double vy;

    /** Takes the ball's position in a frame of simulator tick {@code tick} (−1 when the frame did not say). */
    public void update(double x, double y, long tick) {
        if (havePrevious) {
            double dt = tick >= 0 && previousTick >= 0 && tick > previousTick
                    ? (tick - previousTick) * FRAME_SECONDS : FRAME_SECONDS;
            double dx = x - previousX, dy = y - previousY;
            if (dx * dx + dy * dy > RESTART_JUMP * RESTART_JUMP) {
                vx = 0;
                vy = 0;
            } else {
                double k = 1 / dt;
                vx = dx * k;
                vy = dy * k;
            }
        } else {
            vx = 0;
            vy = 0;
        }
        havePrevious = true;
        previousX = x;
        previousY = y;
        previousTick = tick;
    }

    /** Velocity along x (units/s) after the last {@link #update}. */
    public double vx() {
        return vx;
    }

    public double vy() {
        return vy;
    }
}
