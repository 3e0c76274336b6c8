package org.smas.coach;

import java.util.function.IntPredicate;
import org.smas.geom.Field;

/**
 * The pass the coach has planned and not yet closed, so that it does not plan a new one every frame.
 * A pass ends when the receiver has the ball (within two robot radii of it), when we lose control of the
 * ball, when passer or receiver loses its permit, or after a timeout; then a cool-down keeps the planner
 * quiet for a few frames, and passer and receiver go back to their standing roles.
 */
final class ActivePass {

    /** The receiver has the ball when it is this close to it. */
    static final double RECEIVED_DISTANCE = 2 * Field.ROBOT_RADIUS;

    private final int timeoutFrames;
    private final int cooldownFrames;
    private int passer = -1;
    private int receiver = -1;
    private long startFrame;
    private long quietUntil = Long.MIN_VALUE;

    ActivePass(int timeoutFrames, int cooldownFrames) {
        this.timeoutFrames = timeoutFrames;
        this.cooldownFrames = cooldownFrames;
    }

    boolean isActive() {
        return passer >= 0;
    }

    int passer() {
        return passer;
    }

    int receiver() {
        return receiver;
    }

    boolean involves(int robotId) {
        return isActive() && (robotId == passer || robotId == receiver);
    }

    /** Whether a new pass may be planned on frame {@code n}. */
    boolean mayPlan(long n) {
        return !isActive() && n >= quietUntil;
    }

    void start(PassPlanner.PassPlan plan, long n) {
        passer = plan.passer();
        receiver = plan.receiver();
        startFrame = n;
    }

    /** Whether the pass should end on frame {@code n}. */
    boolean isOver(WorldModel world, long n, IntPredicate permitted) {
        if (!permitted.test(passer) || !permitted.test(receiver) || n - startFrame >= timeoutFrames) {
            return true;
        }
        int rs = world.ourSlot(receiver);
        if (world.ballKnown() && world.ourKnown(rs)
                && world.ourDistance2(rs, world.ballX(), world.ballY()) <= RECEIVED_DISTANCE * RECEIVED_DISTANCE) {
            return true;
        }
        return !world.weControlBall();
    }

    /** Forgets the pass and its cool-down (a new game). */
    void reset() {
        passer = -1;
        receiver = -1;
        quietUntil = Long.MIN_VALUE;
    }

    void end(long n) {
        passer = -1;
        receiver = -1;
        quietUntil = n + cooldownFrames;
    }
}
