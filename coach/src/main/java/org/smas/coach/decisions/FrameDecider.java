package org.smas.coach.decisions;

import java.util.function.IntPredicate;
import java.util.function.LongSupplier;
import org.smas.protocol.CoachInstruction;
import org.smas.protocol.CoordinationMode;
import org.smas.protocol.VisionFrame;

/**
 * The coach's answer to one vision frame, free of threads and sockets: drops a frame that UDP reordered
 * behind one already decided, lets the {@link DecisionCycle} decide, and makes the instruction to send, if
 * any. In lockstep (the frame says so) and in sequential mode every frame is answered, with an empty
 * instruction when there is nothing to say, so robots can wait for it; otherwise only decisions are sent.
 * The coach process calls it from its decision thread; the in-process match engine directly.
 */
public final class FrameDecider {
    /** A frame this far behind the newest is late; farther back means the simulator started again. */
    private static final long REORDER_WINDOW = 40;

    private final DecisionCycle cycle;
    private final CoordinationMode mode;
    private final LongSupplier tags;
    private final IntPredicate permitted;
    private Decision last = Decision.NONE;
    private long reordered;

    /**
     * @param tags      the coach's message tags (shared with the permit desk: one increasing sequence)
     * @param permitted which robots hold a live permit
     */
    public FrameDecider(DecisionCycle cycle, CoordinationMode mode, LongSupplier tags, IntPredicate permitted) {
        this.cycle = cycle;
        this.mode = mode;
        this.tags = tags;
        this.permitted = permitted;
    }

    /** The instruction answering {@code frame}, or {@code null} when nothing is to be sent. */
    public CoachInstruction answer(VisionFrame frame) {
        long decided = cycle.world().frameTag();
        if (frame.tag() <= decided && decided - frame.tag() < REORDER_WINDOW) {
            reordered++; // UDP reordered it: a newer frame was decided already
            last = Decision.NONE;
            return null;
        }
        Decision d = cycle.onFrame(frame, permitted);
        last = d;
        if (!d.isEmpty() || frame.lockstep() || mode == CoordinationMode.SEQUENTIAL) {
            return new CoachInstruction(tags.getAsLong(), frame.tag(), d.team(), d.players(), d.spots());
        }
        return null;
    }

    /** The decision behind the last answer ({@link Decision#NONE} for a dropped frame). */
    public Decision lastDecision() {
        return last;
    }

    /** Frames dropped because a newer one had been decided. */
    public long reordered() {
        return reordered;
    }
}
