package org.smas.rcs;

import java.time.Duration;
import java.util.Objects;
import java.util.concurrent.ArrayBlockingQueue;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.TimeUnit;
import java.util.function.IntConsumer;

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

/**
 * The one thread that owns the robot's brain. Network threads hand it frames, instructions and permit
 * changes through a queue; it decides and hands each action to the {@link ActionSink}.
 *
 * <p>When a frame is decided:
 * <ul>
 *   <li>synchronized mode, real time: at once, on the latest instruction; a frame with a newer one already
 *       queued behind it is skipped (stale);</li>
 *   <li>synchronized mode, lockstep frames: once the coach's answer to it (an instruction whose frame tag is
 *       at least the frame's tag) is held too, or after the answer timeout;</li>
 *   <li>sequential mode: only when an instruction answers it (no instruction, no action);</li>
 *   <li>while the coach is lost: at once, on the last role (the robot keeps playing).</li>
 * </ul>
 */
final class DecisionLoop {
    /** Receives the actions, on the decision thread. */
    @FunctionalInterface
    interface ActionSink {
        void send(RobotAction action);
    }

    private record Permit(int robotId, CoordinationMode mode) {
    }

    private record CoachState(boolean connected) {
    }

    private static final CoachState COACH_UP = new CoachState(true);
    private static final CoachState COACH_DOWN = new CoachState(false);
    private static final long IDLE_POLL_NANOS = TimeUnit.MILLISECONDS.toNanos(100);

    private final BlockingQueue<Object> events = new ArrayBlockingQueue<>(1024);
    private final FuzzyRules rules;
    private final ActionSink sink;
    private final DecisionStats stats;
    private final long answerTimeoutNanos;
    private final IntConsumer onEnded;
    private final Thread thread;
    private volatile boolean running = true;

    // decision-thread state
    private PlayerBrain brain;
    private CoordinationMode mode = CoordinationMode.SYNCHRONIZED;
    private boolean coachUp;
    private VisionFrame pending;
    private long pendingDeadline;
    private long answeredUpTo = -1;
    private boolean ended;

    /**
     * @param onEnded called once on the decision thread, with the robot id, after the action for the first
     *                frame of an ended game was sent
     */
    DecisionLoop(FuzzyRules rules, ActionSink sink, DecisionStats stats, Duration answerTimeout, IntConsumer onEnded,
                 String threadName) {
        this.rules = Objects.requireNonNull(rules);
        this.sink = Objects.requireNonNull(sink);
        this.stats = Objects.requireNonNull(stats);
        this.answerTimeoutNanos = answerTimeout.toNanos();
        this.onEnded = Objects.requireNonNull(onEnded);
        this.thread = new Thread(this::run, threadName);
        this.thread.setDaemon(true);
    }

    void start() {
        thread.start();
    }

    void stop() {
        running = false;
        thread.interrupt();
    }

    void join(Duration timeout) throws InterruptedException {
        thread.join(Math.max(1, timeout.toMillis()));
    }

    // ---- called from any thread

    void onFrame(VisionFrame frame) {
        if (!events.offer(frame)) {
            stats.frameSkipped();
        }
    }

    void onInstruction(CoachInstruction instruction) {
        // instructions must not be lost: wait briefly for room rather than drop
        try {
            if (!events.offer(instruction, 50, TimeUnit.MILLISECONDS)) {
                stats.frameSkipped();
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    void onPermit(int robotId, CoordinationMode mode) {
        offerControl(new Permit(robotId, mode));
    }

    void onCoachConnected(boolean connected) {
        offerControl(connected ? COACH_UP : COACH_DOWN);
    }

    private void offerControl(Object event) {
        try {
            events.put(event);
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }

    // ---- decision thread

    private void run() {
        while (running) {
            Object event;
            try {
                long wait = pending != null ? pendingDeadline - System.nanoTime() : IDLE_POLL_NANOS;
                event = wait > 0 ? events.poll(wait, TimeUnit.NANOSECONDS) : events.poll();
            } catch (InterruptedException e) {
                break;
            }
            if (event == null) {
                if (pending != null && System.nanoTime() - pendingDeadline >= 0) {
                    stats.answerTimedOut();
                    decidePending();
                }
                continue;
            }
            try {
                handle(event);
            } catch (RuntimeException e) {
                // a bad frame must not kill the robot: skip it
                stats.frameSkipped();
                org.slf4j.LoggerFactory.getLogger(DecisionLoop.class).warn("decision failed, frame skipped", e);
            }
        }
    }

    private void handle(Object event) {
        if (event instanceof VisionFrame frame) {
            onFrameEvent(frame);
        } else if (event instanceof CoachInstruction instruction) {
            onInstructionEvent(instruction);
        } else if (event instanceof Permit permit) {
            if (brain == null || brain.robotId() != permit.robotId()) {
                brain = new PlayerBrain(permit.robotId(), TeamStyle.SMAS, rules);
            }
            mode = permit.mode();
            answeredUpTo = -1;
            if (pending != null) {
                decidePending();
            }
        } else if (event instanceof CoachState state) {
            coachUp = state.connected();
            if (!coachUp && pending != null) {
                decidePending();
            }
        }
    }

    private void onFrameEvent(VisionFrame frame) {
        stats.frameSeen();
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
            if (events.peek() instanceof VisionFrame) {
                stats.frameSkipped();
                return;
            }
            decide(frame);
        } else if (answeredUpTo >= frame.tag()) {
            decide(frame);
        } else {
            pending = frame;
            pendingDeadline = mode == CoordinationMode.SEQUENTIAL && !frame.lockstep()
                    ? System.nanoTime() + Long.MAX_VALUE / 4 : System.nanoTime() + answerTimeoutNanos;
        }
    }

    private void onInstructionEvent(CoachInstruction instruction) {
        stats.instructionReceived();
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

    private void decidePending() {
        VisionFrame f = pending;
        pending = null;
        decide(f);
    }

    private void decide(VisionFrame frame) {
        long t0 = System.nanoTime();
        Command c = brain.decide(frame);
        long micros = (System.nanoTime() - t0) / 1000;
        stats.recordDecision(micros);
        sink.send(new RobotAction(frame.tag(), brain.robotId(), c.heading(), c.speed(),
                c.kick() ? ActionOp.MOVE_AND_KICK : ActionOp.MOVE, micros, c.kick() ? brain.passKickTo() : 0));
        stats.actionSent();
        stats.playCounters(brain.passOrders(), brain.passesKicked(), brain.catches());
        if (!ended && frame.state() == GameState.ENDED) {
            ended = true;
            onEnded.accept(brain.robotId());
        }
    }
}
