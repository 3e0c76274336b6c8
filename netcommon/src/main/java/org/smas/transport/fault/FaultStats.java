package org.smas.transport.fault;

/**
 * What a {@link FaultInjector} did so far.
 *
 * @param offered    messages handed to it
 * @param lost       messages it dropped
 * @param duplicated messages it delivered twice
 * @param delayed    messages delivered later than offered
 * @param reordered  messages held back so that later ones overtook them
 * @param failed     deliveries that could not run (the executor had shut down, or the delivery threw)
 */
public record FaultStats(long offered, long lost, long duplicated, long delayed, long reordered, long failed) {

    public static final FaultStats ZERO = new FaultStats(0, 0, 0, 0, 0, 0);

    /** Both injectors' counts together (two teams' links). */
    public FaultStats plus(FaultStats o) {
        return new FaultStats(offered + o.offered, lost + o.lost, duplicated + o.duplicated, delayed + o.delayed,
                reordered + o.reordered, failed + o.failed);
    }
}
