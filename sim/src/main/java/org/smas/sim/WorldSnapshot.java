package org.smas.sim;

import java.util.List;
import org.smas.protocol.GameState;
import org.smas.report.Score;
import org.smas.sim.play.Goal;
import org.smas.sim.plan.CoachPlan;

/**
 * An immutable picture of the match after a tick, for views (the control panel) and tests: the clock, the score,
 * the ball, the robots, the traffic and the coach's plan. Built on the match thread, safe to read from any thread.
 *
 * @param robots the ten robots, ids 6–15 in order
 * @param goals  every goal so far
 * @param plan   what the coach has ordered (from its instruction copies), {@link CoachPlan#NONE} if nothing
 */
public record WorldSnapshot(Time time, Score score, List<Goal> goals, Ball ball, List<RobotView> robots,
                            Traffic traffic, CoachPlan plan) {

    /**
     * Where the match stands in time.
     *
     * @param tick       ticks played
     * @param totalTicks ticks of the whole match
     * @param tickMs     step length
     * @param clock      how ticks are paced
     */
    public record Time(long tick, long totalTicks, int tickMs, GameState state, ClockMode clock) {
        /** Simulated seconds played. */
        public double simulatedSeconds() {
            return tick * tickMs / 1000.0;
        }

        /** Simulated seconds left. */
        public double remainingSeconds() {
            return Math.max(0, totalTicks - tick) * tickMs / 1000.0;
        }
    }

    /**
     * The ball: position, velocity, and the robot that last touched it (0 for none).
     */
    public record Ball(double x, double y, double vx, double vy, int lastToucher) {
    }

    /**
     * @param framesSent    vision frames published
     * @param lateOrMissing remote answers that did not arrive in time for their tick
     */
    public record Traffic(long framesSent, long lateOrMissing) {
        public static final Traffic NONE = new Traffic(0, 0);
    }

    public WorldSnapshot {
        robots = List.copyOf(robots);
        goals = List.copyOf(goals);
        plan = plan == null ? CoachPlan.NONE : plan;
    }

    /** Simulated seconds played. */
    public double simulatedSeconds() {
        return time.simulatedSeconds();
    }

    /** Simulated seconds left. */
    public double remainingSeconds() {
        return time.remainingSeconds();
    }

    public RobotView robot(int id) {
        for (RobotView r : robots) {
            if (r.id() == id) {
                return r;
            }
        }
        return null;
    }
}
