package org.smas.match.inproc;

import java.util.ArrayList;
import java.util.List;
import org.smas.transport.fault.FaultFates;
import org.smas.transport.fault.FaultSpec;
import org.smas.transport.fault.FaultStats;

/**
 * The injected network faults of an in-process match ({@code --faults}): how many copies of each delivery
 * arrive — none (lost), one, or two (duplicated). The streams are the ones the processes fault, each with the
 * fates the processes' injector of that stream draws (the same {@link FaultFates}, seeded by
 * {@link FaultSpec#streamSeed} with the same stream name): each vision datagram to each subscriber (the
 * simulator's frames out), each robot action (the simulator's actions in) and each coach instruction to each
 * robot (the coach's instructions out). Loss and duplication only: a match without time has no delay, jitter
 * or reorder ({@link #check}).
 */
final class LinkFaults {
    private final FaultSpec spec;
    private final long seed;
    private final Stream frames;
    private final Stream actions;
    private final Stream instructions;

    private LinkFaults(FaultSpec spec, long seed) {
        this.spec = spec;
        this.seed = seed;
        this.frames = new Stream(spec, seed, FaultSpec.VISION_STREAM);
        this.actions = new Stream(spec, seed, FaultSpec.ACTIONS_STREAM);
        this.instructions = new Stream(spec, seed, FaultSpec.INSTRUCTIONS_STREAM);
    }

    /** No faults. */
    static LinkFaults none() {
        return new LinkFaults(FaultSpec.NONE, 1);
    }

    /** The faults of {@code spec} seeded by {@code seed} (the match's {@code --faults-seed}). */
    static LinkFaults of(FaultSpec spec, long seed) {
        check(spec);
        return new LinkFaults(spec, seed);
    }

    /** Refuses, with a one-line reason, the faults that need time. */
    static void check(FaultSpec spec) {
        List<String> timed = new ArrayList<>();
        if (!spec.delay().isZero()) {
            timed.add("delay");
        }
        if (!spec.jitter().isZero()) {
            timed.add("jitter");
        }
        if (spec.reorder() > 0) {
            timed.add("reorder");
        }
        if (!timed.isEmpty()) {
            throw new IllegalArgumentException("--faults: the inproc engine injects loss and dup only, not "
                    + String.join(" or ", timed) + " (they need time, and here every message arrives within its "
                    + "tick); use --engine processes");
        }
    }

    /** Copies of one vision datagram that reach one subscriber. */
    int frameCopies() {
        return frames.copies();
    }

    /** Copies of one robot action that reach the simulator. */
    int actionCopies() {
        return actions.copies();
    }

    /** Copies of one coach instruction that reach one robot. */
    int instructionCopies() {
        return instructions.copies();
    }

    FaultSpec spec() {
        return spec;
    }

    long seed() {
        return seed;
    }

    FaultStats frames() {
        return frames.stats();
    }

    FaultStats actions() {
        return actions.stats();
    }

    FaultStats instructions() {
        return instructions.stats();
    }

    /** One stream's fates and what they did, counted as a {@code FaultInjector} counts. */
    private static final class Stream {
        private final FaultFates fates;
        private long offered;
        private long lost;
        private long duplicated;

        Stream(FaultSpec spec, long seed, String name) {
            // like the processes, no faults (also loss=0) means no fault layer: nothing drawn, nothing counted
            this.fates = spec.isNone() ? null : new FaultFates(spec, FaultSpec.streamSeed(seed, name));
        }

        int copies() {
            if (fates == null) {
                return 1;
            }
            offered++;
            FaultFates.Fate fate = fates.next();
            if (fate.lost()) {
                lost++;
                return 0;
            }
            if (fate.duplicated()) {
                duplicated++;
                return 2;
            }
            return 1;
        }

        FaultStats stats() {
            return new FaultStats(offered, lost, duplicated, 0, 0, 0);
        }
    }
}
