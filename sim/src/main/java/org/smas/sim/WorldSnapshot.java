package org.smas.sim;

import java.util.List;
import org.smas.protocol.GameState;
import org.smas.sim.play.Goal;
import org.smas.sim.plan.CoachPlan;

/**
 * An immutable picture of the match after a tick, for views (the control panel) and tests: bodies, score,
 * clock and the remote robots' state. Built on the match thread, safe to read from any thread.
 *
 * @param tick          ticks played
 * @param totalTicks    ticks of the whole match
 * @param tickMs        step length
 * @param state         game state
 * @param clock         how ticks are paced
 * @param scoreWest     goals of the west team
 * @param scoreEast     goals of the east team
 * @param ballX         ball position
 * @param ballY         ball position
 * @param ballVx        ball velocity
 * @param ballVy        ball velocity
 * @param robots        the ten robots, ids 6–15 in order
 * @param goals         every goal so far
 * @param lastToucher   the robot that last touched the ball, or 0
 * @param framesSent    vision frames published
 * @param lateOrMissing remote answers that did not arrive in time for their tick
 * @param plan          what the coach has ordered (from its instruction copies), {@link CoachPlan#NONE} if nothing
 */
public record WorldSnapshot(long tick, long totalTicks, int tickMs, GameState state, ClockMode clock, int scoreWest,
                            int scoreEast, double ballX, double ballY, double ballVx, double ballVy,
                            List<RobotView> robots, List<Goal> goals, int lastToucher, long framesSent,
                            long lateOrMissing, CoachPlan plan) {

    public WorldSnapshot {
        robots = List.copyOf(robots);
        goals = List.copyOf(goals);
        plan = plan == null ? CoachPlan.NONE : plan;
    }

    /** A picture without a coach's plan. */
    public WorldSnapshot(long tick, long totalTicks, int tickMs, GameState state, ClockMode clock, int scoreWest,
                         int scoreEast, double ballX, double ballY, double ballVx, double ballVy,
                         List<RobotView> robots, List<Goal> goals, int lastToucher, long framesSent,
                         long lateOrMissing) {
        this(tick, totalTicks, tickMs, state, clock, scoreWest, scoreEast, ballX, ballY, ballVx, ballVy, robots, goals,
                lastToucher, framesSent, lateOrMissing, CoachPlan.NONE);
    }

    /** Simulated seconds played. */
    public double simulatedSeconds() {
        return tick * tickMs / 1000.0;
    }

    /** Simulated seconds left. */
    public double remainingSeconds() {
        return Math.max(0, totalTicks - tick) * tickMs / 1000.0;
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
