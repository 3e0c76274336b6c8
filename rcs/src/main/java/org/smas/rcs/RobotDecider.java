package org.smas.rcs;

import java.util.Objects;
import java.util.function.IntConsumer;
import java.util.function.IntFunction;
import java.util.function.LongSupplier;
import org.smas.protocol.CoachInstruction;
import org.smas.protocol.CoordinationMode;
import org.smas.protocol.RobotAction;
import org.smas.protocol.VisionFrame;
import org.smas.rcs.behaviour.FuzzyRules;
import org.smas.rcs.hosted.HostedRobots;

/**
 * When a robot decides, free of threads and sockets: it takes frames, coach instructions and permit changes
 * one at a time (from one thread) and hands each action to the {@link ActionSink}. The RCS process drives it
 * from its decision thread ({@link DecisionLoop}); the in-process match engine calls it directly.
 *
 * <p>Who plays the robot ({@link RobotPlayer}) says when a frame is decided: our coached brain
 * ({@link CoachedPlayer}) waits for the coach's answer as the mode says; a hosted team's brain
 * ({@link HostedPlayer}) decides every frame of the running game at once. The caller may skip a frame that a newer
 * one already follows: {@link #onFrame(VisionFrame, boolean)}.
 */
public final class RobotDecider {
    /** Receives the actions. */
    @FunctionalInterface
    public interface ActionSink {
        void send(RobotAction action);
    }

    private final DecisionStats stats;
    private final ActionSender out;
    private final LongSupplier nanoClock;
    /** Our coached brain unless a hosted team's was set ({@link #hostBrain}): chosen before the first permit. */
    private RobotPlayer player;

    /**
     * @param answerTimeoutNanos longest wait for the coach's answer to a lockstep frame
     * @param onEnded            called once, with the robot id, after the action for the first frame of an ended
     *                           game was sent
     * @param nanoClock          monotonic clock for the answer deadline and the decision time
     */
    public RobotDecider(FuzzyRules rules, ActionSink sink, DecisionStats stats, long answerTimeoutNanos,
                        IntConsumer onEnded, LongSupplier nanoClock) {
        Objects.requireNonNull(rules);
        this.stats = Objects.requireNonNull(stats);
        this.out = new ActionSender(Objects.requireNonNull(sink), stats, Objects.requireNonNull(onEnded));
        this.nanoClock = Objects.requireNonNull(nanoClock);
        this.player = new CoachedPlayer(rules, out, stats, answerTimeoutNanos, nanoClock);
    }

    /**
     * Plays the permit's robot with a hosted team's brain instead of ours (before the first permit): it decides
     * every frame of the running game at once and reads no instruction.
     */
    public void hostBrain(IntFunction<HostedRobots> host) {
        player = new HostedPlayer(host, out, stats, nanoClock);
    }

    /** The coach granted (or re-granted) the permit for this robot. */
    public void onPermit(int robotId, CoordinationMode permitMode) {
        player.onPermit(robotId, permitMode);
    }

    /**
     * The simulator restarted (a new session under a team secret): frame numbers start again, so the coach's
     * answers to the old run's frames answer nothing now, and a frame held for an answer is dropped.
     */
    public void onNewSession() {
        player.onNewSession();
    }

    public void onCoachConnected(boolean connected) {
        player.onCoachConnected(connected);
    }

    /**
     * A vision frame.
     *
     * @param newerQueued a newer frame already waits behind this one (real time skips this one then)
     */
    public void onFrame(VisionFrame frame, boolean newerQueued) {
        stats.frameSeen();
        player.onFrame(frame, newerQueued);
    }

    public void onInstruction(CoachInstruction instruction) {
        stats.instructionReceived();
        player.onInstruction(instruction);
    }

    /** Whether a frame waits for the coach's answer. */
    public boolean waiting() {
        return player.waiting();
    }

    /** Nanos (of the clock) until the held frame's answer deadline; meaningful while {@link #waiting()}. */
    public long nanosToDeadline() {
        return player.nanosToDeadline();
    }

    /** The answer deadline may have passed: decides the held frame without its answer if so. */
    public void onDeadline() {
        player.onDeadline();
    }

    /** The robot this decides for, or 0 before the permit. */
    public int robotId() {
        return player.robotId();
    }
}
