package org.smas.coach.passes;

import java.util.function.IntPredicate;
import org.smas.coach.world.WorldModel;
import org.smas.geom.BallTrack;
import org.smas.geom.Field;

/**
 * The pass the coach has planned and not yet closed, so that it does not plan a new one every frame.
 * A pass ends when the receiver has the ball (within two robot radii of it), when passer or receiver loses its
 * permit, or after a timeout; before the kick also when we lose control of the ball, and once the ball rolls as
 * soon as it cannot arrive (an opponent reaches its line first: the pass is called off); then a cool-down keeps the
 * planner quiet for a few frames, and passer and receiver go back to their standing roles.
 */
public final class ActivePass {

    /** The receiver has the ball when it is this close to it. */
    static final double RECEIVED_DISTANCE = 2 * Field.ROBOT_RADIUS;

    /** Below this the ball is as good as stopped: whoever is nearest plays it, the pass is judged as before. */
    static final double ROLLING_SPEED = 0.1;
    /** A kicked pass is called off when an opponent would reach its line this much (s) before it passes. */
    static final double CALL_OFF_MARGIN_S = -0.1;

    private final int timeoutFrames;
    private boolean kicked;
    private final int cooldownFrames;
    private int passer = -1;
    private int receiver = -1;
    private long startFrame;
    private long quietUntil = Long.MIN_VALUE;

    public ActivePass(int timeoutFrames, int cooldownFrames) {
        this.timeoutFrames = timeoutFrames;
        this.cooldownFrames = cooldownFrames;
    }

    public boolean isActive() {
        return passer >= 0;
    }

    public int passer() {
        return passer;
    }

    public int receiver() {
        return receiver;
    }

    public boolean involves(int robotId) {
        return isActive() && (robotId == passer || robotId == receiver);
    }

    /** Whether a new pass may be planned on frame {@code n}. */
    public boolean mayPlan(long n) {
        return !isActive() && n >= quietUntil;
    }

    public void start(PassPlanner.PassPlan plan, long n) {
        passer = plan.passer();
        receiver = plan.receiver();
        startFrame = n;
        kicked = false;
    }

    /** Why the pass ends on frame {@code n}, or {@code null} while it goes on. */
    public PassEnd ending(WorldModel world, long n, IntPredicate permitted) {
        if (!permitted.test(passer) || !permitted.test(receiver)) {
            return PassEnd.PERMIT_LOST;
        }
        if (n - startFrame >= timeoutFrames) {
            return PassEnd.TIMED_OUT;
        }
        int rs = world.ourSlot(receiver);
        if (world.ballKnown() && world.ourKnown(rs)
                && world.ourDistance2(rs, world.ballX(), world.ballY()) <= RECEIVED_DISTANCE * RECEIVED_DISTANCE) {
            return kicked ? PassEnd.RECEIVED : PassEnd.MET_UNKICKED;
        }
        double speed = Math.hypot(world.ballVx(), world.ballVy());
        if (!kicked && speed > BallTrack.KICKED_SPEED) {
            kicked = true;
        }
        if (kicked && speed > ROLLING_SPEED && world.ballKnown() && world.ourKnown(rs)) {
            return canArrive(world, rs, speed) ? null : PassEnd.CALLED_OFF;
        }
        return world.weControlBall() ? null : PassEnd.CONTROL_LOST;
    }

    /**
     * Whether the rolling ball can still reach the receiver first: its line from where it is now, at its speed,
     * rated like the pass was. When it cannot, the pass is called off, which frees both players to play the ball.
     */
    private boolean canArrive(WorldModel world, int receiverSlot, double speed) {
        double bx = world.ballX(), by = world.ballY();
        double ux = world.ballVx() / speed, uy = world.ballVy() / speed;
        InterceptionModel.Lane lane = InterceptionModel.lane(world, bx, by, bx + ux, by + uy, world.ourX(receiverSlot),
                world.ourY(receiverSlot), world.ourSlot(passer), receiverSlot, 0, speed);
        return lane != null && lane.marginS() >= CALL_OFF_MARGIN_S;
    }

    /** Forgets the pass and its cool-down (a new game). */
    public void reset() {
        passer = -1;
        receiver = -1;
        quietUntil = Long.MIN_VALUE;
    }

    public void end(long n) {
        passer = -1;
        receiver = -1;
        quietUntil = n + cooldownFrames;
    }
}
