package org.smas.transport.fault;

import java.util.SplittableRandom;

/**
 * The fates a {@link FaultSpec} deals to one stream of messages, one per message in order, from a seeded
 * random sequence: the same spec and seed give the same fates to the n-th message, whoever carries it — the
 * {@link FaultInjector} of a socket or the in-process match's links. Not thread-safe.
 */
public final class FaultFates {
    /**
     * One message's fate.
     *
     * @param lost       never delivered (the other fields are then meaningless)
     * @param duplicated delivered twice
     * @param heldBack   held back so that later messages overtake it
     * @param delayNanos extra delay before delivery (delay ± jitter, never negative)
     */
    public record Fate(boolean lost, boolean duplicated, boolean heldBack, long delayNanos) {
    }

    private final FaultSpec spec;
    private final SplittableRandom random;
    private final long delayNanos;
    private final long jitterNanos;

    public FaultFates(FaultSpec spec, long seed) {
        this.spec = spec;
        this.random = new SplittableRandom(seed);
        this.delayNanos = spec.delay().toNanos();
        this.jitterNanos = spec.jitter().toNanos();
    }

    public FaultSpec spec() {
        return spec;
    }

    /** The next message's fate. A fault the spec leaves at zero draws nothing from the sequence. */
    public Fate next() {
        boolean lose = spec.loss() > 0 && random.nextDouble() < spec.loss();
        boolean twice = spec.dup() > 0 && random.nextDouble() < spec.dup();
        boolean holdBack = spec.reorder() > 0 && random.nextDouble() < spec.reorder();
        long d = delayNanos;
        if (jitterNanos > 0) {
            d += random.nextLong(-jitterNanos, jitterNanos + 1);
        }
        return new Fate(lose, twice, holdBack, Math.max(0, d));
    }
}
