package org.smas.rcs;

import java.util.function.LongSupplier;
import org.smas.protocol.CoachInstruction;
import org.smas.protocol.CoordinationMode;
import org.smas.protocol.GameState;
import org.smas.protocol.VisionFrame;
import org.smas.rcs.behaviour.Command;
import org.smas.rcs.behaviour.FuzzyRules;
import org.smas.rcs.behaviour.PlayerBrain;
import org.smas.rcs.behaviour.TeamStyle;

/**
 * Our own brain playing the permit's robot to the coach's instructions.
 *
 * <p>When a frame is decided:
 * <ul>
 *   <li>synchronized mode, real time: at once, on the latest instruction (a frame that a newer one already follows
 *       is skipped);</li>
 *   <li>synchronized mode, lockstep frames: once the coach's answer to it (an instruction whose frame tag is
 *       at least the frame's tag) is held too, or at the answer deadline ({@link #onDeadline()});</li>
 *   <li>sequential mode: only when an instruction answers it (no instruction, no action);</li>
 *   <li>while the coach is lost: at once, on the last role (the robot keeps playing).</li>
 * </ul>
 */
final class CoachedPlayer implements RobotPlayer {
    private final FuzzyRules rules;
    private final ActionSender out;
    private final DecisionStats stats;
    private final long answerTimeoutNanos;
    private final LongSupplier nanoClock;

    private PlayerBrain brain;
    private final KickOffRehearsal rehearsal;
    private CoordinationMode mode = CoordinationMode.SYNCHRONIZED;
    private boolean coachUp;
    private VisionFrame pending;
    private long pendingDeadline;
    private long answeredUpTo = -1;

    /**
     * @param answerTimeoutNanos longest wait for the coach's answer to a lockstep frame
     * @param nanoClock          monotonic clock for the answer deadline and the decision time
     */
    CoachedPlayer(FuzzyRules rules, ActionSender out, DecisionStats stats, long answerTimeoutNanos,
                  LongSupplier nanoClock) {
        this.rules = rules;
        this.rehearsal = new KickOffRehearsal(rules);
        this.out = out;
        this.stats = stats;
        this.answerTimeoutNanos = answerTimeoutNanos;
        this.nanoClock = nanoClock;
    }

    @Override
    public void onPermit(int robotId, CoordinationMode permitMode) {
        if (brain == null || brain.robotId() != robotId) {
            brain = new PlayerBrain(robotId, TeamStyle.SMAS, rules);
        }
        mode = permitMode;
        answeredUpTo = -1;
        if (pending != null) {
            decidePending();
        }
    }

    /** The coach's answers to the old run's frames answer nothing now, and a frame held for one is dropped. */
    @Override
    public void onNewSession() {
        answeredUpTo = -1;
        if (pending != null) {
            stats.frameSkipped();
            pending = null;
        }
    }

    @Override
    public void onCoachConnected(boolean connected) {
        coachUp = connected;
        if (!coachUp && pending != null) {
            decidePending();
        }
    }

    @Override
    public void onFrame(VisionFrame frame, boolean newerQueued) {
        if (brain == null) {
            stats.frameSkipped();
            return;
        }
        if (pending != null) {
            // a newer frame came before the answer to the held one
            if (mode == CoordinationMode.SEQUENTIAL) {
                stats.frameSkipped();
                pending = null;
            } else {
                stats.decidedUnanswered();
                decidePending();
            }
        }
        boolean waitForAnswer = coachUp && (mode == CoordinationMode.SEQUENTIAL || frame.lockstep());
        if (!waitForAnswer) {
            if (newerQueued) {
                stats.frameSkipped();
                return;
            }
            decide(frame);
        } else if (answeredUpTo >= frame.tag()) {
            decide(frame);
        } else {
            pending = frame;
            pendingDeadline = mode == CoordinationMode.SEQUENTIAL && !frame.lockstep()
                    ? nanoClock.getAsLong() + Long.MAX_VALUE / 4 : nanoClock.getAsLong() + answerTimeoutNanos;
        }
    }

    @Override
    public void onInstruction(CoachInstruction instruction) {
        if (brain != null) {
            brain.instruct(instruction);
        }
        long answers = instruction.frameTag();
        if (answers >= 0) {
            answeredUpTo = Math.max(answeredUpTo, answers);
        }
        if (pending != null && (answers >= pending.tag() || (answers < 0 && mode == CoordinationMode.SEQUENTIAL))) {
            decidePending();
        }
    }

    @Override
    public boolean waiting() {
        return pending != null;
    }

    @Override
    public long nanosToDeadline() {
        return pendingDeadline - nanoClock.getAsLong();
    }

    /** Decides the held frame without its answer once the deadline has passed. */
    @Override
    public void onDeadline() {
        if (pending != null && nanoClock.getAsLong() - pendingDeadline >= 0) {
            stats.answerTimedOut();
            decidePending();
        }
    }

    @Override
    public int robotId() {
        return brain == null ? 0 : brain.robotId();
    }

    /** Waiting real-time frames played as running ones, before the kick-off ({@link KickOffRehearsal}). */
    long rehearsed() {
        return rehearsal.frames();
    }

    private void decidePending() {
        VisionFrame f = pending;
        pending = null;
        decide(f);
    }

    private void decide(VisionFrame frame) {
        long t0 = nanoClock.getAsLong();
        Command c = brain.decide(frame);
        long micros = (nanoClock.getAsLong() - t0) / 1000;
        out.send(frame, brain.robotId(), c, micros, c.kick() ? brain.passKickTo() : 0, null);
        stats.playCounters(brain.passOrders(), brain.passesKicked(), brain.catches());
        // after the answer is out: the rehearsal delays no action
        rehearsal.rehearse(frame, brain.robotId());
        if (frame.state() == GameState.ENDED) {
            out.gameEnded(brain.robotId());
        }
    }
}
