package org.smas.rcs;

import java.util.Objects;
import java.util.function.IntConsumer;
import java.util.function.IntFunction;
import java.util.function.LongSupplier;
import org.smas.protocol.ActionOp;
import org.smas.protocol.CoachInstruction;
import org.smas.protocol.CoordinationMode;
import org.smas.protocol.GameState;
import org.smas.protocol.RobotAction;
import org.smas.protocol.VisionFrame;
import org.smas.rcs.behaviour.Command;
import org.smas.rcs.behaviour.FuzzyRules;
import org.smas.rcs.behaviour.PlayerBrain;
import org.smas.rcs.behaviour.TeamStyle;
import org.smas.rcs.hosted.HostedRobots;

/**
 * When a robot decides, free of threads and sockets: it takes frames, coach instructions and permit changes
 * one at a time (from one thread) and hands each action to the {@link ActionSink}. The RCS process drives it
 * from its decision thread ({@link DecisionLoop}); the in-process match engine calls it directly.
 *
 * <p>When a frame is decided:
 * <ul>
 *   <li>synchronized mode, real time: at once, on the latest instruction (the caller may skip a frame that a
 *       newer one already follows: {@link #onFrame(VisionFrame, boolean)});</li>
 *   <li>synchronized mode, lockstep frames: once the coach's answer to it (an instruction whose frame tag is
 *       at least the frame's tag) is held too, or at the answer deadline ({@link #onDeadline()});</li>
 *   <li>sequential mode: only when an instruction answers it (no instruction, no action);</li>
 *   <li>while the coach is lost: at once, on the last role (the robot keeps playing).</li>
 * </ul>
 */
public final class RobotDecider {
    /** Receives the actions. */
    @FunctionalInterface
    public interface ActionSink {
        void send(RobotAction action);
    }

    private final FuzzyRules rules;
    private final ActionSink sink;
    private final DecisionStats stats;
    private final long answerTimeoutNanos;
    private final IntConsumer onEnded;
    private final LongSupplier nanoClock;

    private PlayerBrain brain;
    /** The robot's brain when a hosted team plays it ({@code --brain teambots:CLASS}), else {@code null}. */
    private HostedPlayer hosted;
    private CoordinationMode mode = CoordinationMode.SYNCHRONIZED;
    private boolean coachUp;
    private VisionFrame pending;
    private long pendingDeadline;
    private long answeredUpTo = -1;
    private boolean ended;

    /**
     * @param answerTimeoutNanos longest wait for the coach's answer to a lockstep frame
     * @param onEnded            called once, with the robot id, after the action for the first frame of an ended
     *                           game was sent
     * @param nanoClock          monotonic clock for the answer deadline and the decision time
     */
    public RobotDecider(FuzzyRules rules, ActionSink sink, DecisionStats stats, long answerTimeoutNanos,
                        IntConsumer onEnded, LongSupplier nanoClock) {
        this.rules = Objects.requireNonNull(rules);
        this.sink = Objects.requireNonNull(sink);
        this.stats = Objects.requireNonNull(stats);
        this.answerTimeoutNanos = answerTimeoutNanos;
        this.onEnded = Objects.requireNonNull(onEnded);
        this.nanoClock = Objects.requireNonNull(nanoClock);
    }

    /**
     * Plays the permit's robot with a hosted team's brain instead of ours (before the first permit): it decides
     * every frame of the running game at once and reads no instruction.
     */
    public void hostBrain(IntFunction<HostedRobots> host) {
        hosted = new HostedPlayer(host);
    }

    /** The coach granted (or re-granted) the permit for this robot. */
    public void onPermit(int robotId, CoordinationMode permitMode) {
        if (hosted != null) {
            hosted.onPermit(robotId);
            return;
        }
        if (brain == null || brain.robotId() != robotId) {
            brain = new PlayerBrain(robotId, TeamStyle.SMAS, rules);
        }
        mode = permitMode;
        answeredUpTo = -1;
        if (pending != null) {
            decidePending();
        }
    }

    /**
     * The simulator restarted (a new session under a team secret): frame numbers start again, so the coach's
     * answers to the old run's frames answer nothing now, and a frame held for an answer is dropped.
     */
    public void onNewSession() {
        answeredUpTo = -1;
        if (pending != null) {
            stats.frameSkipped();
            pending = null;
        }
    }

    public void onCoachConnected(boolean connected) {
        coachUp = connected;
        if (!coachUp && pending != null) {
            decidePending();
        }
    }

    /**
     * A vision frame.
     *
     * @param newerQueued a newer frame already waits behind this one (real time skips this one then)
     */
    public void onFrame(VisionFrame frame, boolean newerQueued) {
        stats.frameSeen();
        if (hosted != null) {
            hostedFrame(frame, newerQueued);
            return;
        }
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

    public void onInstruction(CoachInstruction instruction) {
        stats.instructionReceived();
        if (hosted != null) {
            return; // a hosted team follows no coach
        }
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

    /** Whether a frame waits for the coach's answer. */
    public boolean waiting() {
        return pending != null;
    }

    /** Nanos (of the clock) until the held frame's answer deadline; meaningful while {@link #waiting()}. */
    public long nanosToDeadline() {
        return pendingDeadline - nanoClock.getAsLong();
    }

    /** The answer deadline may have passed: decides the held frame without its answer if so. */
    public void onDeadline() {
        if (pending != null && nanoClock.getAsLong() - pendingDeadline >= 0) {
            stats.answerTimedOut();
            decidePending();
        }
    }

    /** The robot this decides for, or 0 before the permit. */
    public int robotId() {
        if (hosted != null) {
            return hosted.robotId();
        }
        return brain == null ? 0 : brain.robotId();
    }

    /** A hosted brain steps on the running game's frames; at the end it sends its last command and finishes. */
    private void hostedFrame(VisionFrame frame, boolean newerQueued) {
        if (hosted.robotId() == 0 || (frame.state() != GameState.RUNNING && frame.state() != GameState.ENDED)) {
            stats.frameSkipped();
            return;
        }
        if (frame.state() == GameState.ENDED) {
            send(frame, hosted.last(), 0, 0, hosted.displayString());
            hosted.finish();
            if (!ended) {
                ended = true;
                onEnded.accept(hosted.robotId());
            }
            return;
        }
        if (newerQueued) {
            stats.frameSkipped();
            return;
        }
        long t0 = nanoClock.getAsLong();
        Command c = hosted.step(frame);
        send(frame, c, (nanoClock.getAsLong() - t0) / 1000, 0, hosted.displayString());
    }

    private void send(VisionFrame frame, Command c, long micros, int passTo, String displayString) {
        stats.recordDecision(micros);
        sink.send(new RobotAction(frame.tag(), robotId(), c.heading(), c.speed(),
                c.kick() ? ActionOp.MOVE_AND_KICK : ActionOp.MOVE, micros, passTo, displayString, null));
        stats.actionSent();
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
        send(frame, c, micros, c.kick() ? brain.passKickTo() : 0, null);
        stats.playCounters(brain.passOrders(), brain.passesKicked(), brain.catches());
        if (!ended && frame.state() == GameState.ENDED) {
            ended = true;
            onEnded.accept(brain.robotId());
        }
    }
}
