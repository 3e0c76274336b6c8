package org.smas.rcs;

import java.time.Duration;
import java.util.Objects;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicLong;
import io.netty.util.concurrent.DefaultEventExecutor;
import io.netty.util.concurrent.DefaultThreadFactory;
import io.netty.util.concurrent.EventExecutor;
import io.netty.util.concurrent.ScheduledFuture;
import java.util.function.IntConsumer;

import org.smas.protocol.CoachInstruction;
import org.smas.protocol.CoordinationMode;
import org.smas.protocol.VisionFrame;
import org.smas.rcs.behaviour.FuzzyRules;

/**
 * Where the robot's {@link RobotDecider} runs: one executor takes frames, instructions and permit changes in
 * order and the decider decides (see there when), handing each action to the {@link ActionSink}. In the RCS
 * process the executor is the process's one shared event loop ({@code EventLoops.shareOneLoop()}), which also
 * serves the sockets: a frame or instruction is decided on the thread that read it, and the action is written
 * on that same thread, with no hand-off. Without a shared loop the loop has a thread of its own.
 */
final class DecisionLoop {
    /** Receives the actions, on the decision thread. */
    @FunctionalInterface
    interface ActionSink extends RobotDecider.ActionSink {
    }

    private final DecisionStats stats;
    private final RobotDecider decider;
    private final EventExecutor executor;
    private final boolean ownExecutor;
    /** A frame this far behind the newest is late; farther back means the simulator started again. */
    static final long REORDER_WINDOW = 40;
    /** Frames handed in so far: real time skips a frame when a later one is already on its way. */
    private final AtomicLong arrivals = new AtomicLong();
    // executor state: tag of the newest frame decided on, to skip frames that UDP reordered behind it
    private long newestFrame = Long.MIN_VALUE;
    private volatile boolean running = true;
    // executor state
    private ScheduledFuture<?> deadlineCheck;

    /**
     * @param executor where to decide (the process's shared event loop), or {@code null} for a thread of its
     *                 own named {@code threadName}
     * @param onEnded  called once on the decision thread, with the robot id, after the action for the first
     *                 frame of an ended game was sent
     */
    DecisionLoop(FuzzyRules rules, ActionSink sink, DecisionStats stats, Duration answerTimeout, IntConsumer onEnded,
                 String threadName, EventExecutor executor) {
        this.stats = Objects.requireNonNull(stats);
        this.decider = new RobotDecider(rules, sink, stats, answerTimeout.toNanos(), onEnded, System::nanoTime);
        this.ownExecutor = executor == null;
        this.executor = executor != null ? executor : new DefaultEventExecutor(new DefaultThreadFactory(threadName, true));
    }

    /** Plays the robot with a hosted team's brain (before the first permit): {@link RobotDecider#hostBrain}. */
    void hostBrain(java.util.function.IntFunction<org.smas.rcs.hosted.HostedRobots> host) {
        decider.hostBrain(host);
    }

    void stop() {
        running = false;
        if (ownExecutor) {
            executor.shutdownGracefully(0, 100, TimeUnit.MILLISECONDS);
        }
    }

    void join(Duration timeout) throws InterruptedException {
        if (ownExecutor) {
            executor.awaitTermination(Math.max(1, timeout.toMillis()), TimeUnit.MILLISECONDS);
        }
    }

    // ---- called from any thread (inline when already on the executor)

    void onFrame(VisionFrame frame) {
        long seq = arrivals.incrementAndGet();
        // the per-frame path allocates nothing when it runs on the loop that read the frame
        if (running && executor.inEventLoop()) {
            frameNow(frame, seq);
        } else {
            run(() -> frameNow(frame, seq));
        }
    }

    /** A restarted simulator (a new session): its frame numbers start again, and no old answer holds. */
    void onNewSession() {
        run(() -> {
            newestFrame = Long.MIN_VALUE;
            decider.onNewSession();
        });
    }

    void onInstruction(CoachInstruction instruction) {
        if (running && executor.inEventLoop()) {
            instructionNow(instruction);
        } else {
            run(() -> instructionNow(instruction));
        }
    }

    private void frameNow(VisionFrame frame, long seq) {
        try {
            decider.onFrame(frame, arrivals.get() > seq || reordered(frame.tag()));
        } catch (RuntimeException e) {
            skipped(e);
        }
        armDeadline();
    }

    /**
     * Whether a frame is a few behind the newest one decided on (UDP reordered it). Only the arrival order and this
     * small window count: a frame number far ahead (forged, or of an earlier run of the simulator) is followed by
     * the next real frame, which is far behind it and starts the window again, so it cannot stall the robot.
     */
    private boolean reordered(long tag) {
        if (tag < newestFrame && newestFrame - tag < REORDER_WINDOW) {
            return true;
        }
        newestFrame = tag;
        return false;
    }

    private void instructionNow(CoachInstruction instruction) {
        try {
            decider.onInstruction(instruction);
        } catch (RuntimeException e) {
            skipped(e);
        }
        armDeadline();
    }

    void onPermit(int robotId, CoordinationMode mode) {
        run(() -> decider.onPermit(robotId, mode));
    }

    void onCoachConnected(boolean connected) {
        run(() -> decider.onCoachConnected(connected));
    }

    private void run(Runnable work) {
        if (!running) {
            return;
        }
        if (executor.inEventLoop()) {
            handle(work);
        } else {
            try {
                executor.execute(() -> handle(work));
            } catch (java.util.concurrent.RejectedExecutionException e) {
                // stopping
            }
        }
    }

    private void handle(Runnable work) {
        try {
            work.run();
        } catch (RuntimeException e) {
            skipped(e);
        }
        armDeadline();
    }

    /** A bad frame must not kill the robot: it is skipped. */
    private void skipped(RuntimeException e) {
        stats.frameSkipped();
        org.slf4j.LoggerFactory.getLogger(DecisionLoop.class).warn("decision failed, frame skipped", e);
    }

    /** One timer at a time watches the held frame's answer deadline. */
    private void armDeadline() {
        if (decider.waiting() && (deadlineCheck == null || deadlineCheck.isDone()) && running) {
            deadlineCheck = executor.schedule(() -> {
                deadlineCheck = null;
                handle(decider::onDeadline);
            }, Math.max(0, decider.nanosToDeadline()), TimeUnit.NANOSECONDS);
        }
    }
}
