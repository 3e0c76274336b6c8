package org.smas.sim.replay;

/**
 * The first place a replay differs from its log.
 *
 * @param tick     the tick
 * @param objectId the object (ball 5, robots 6–15) or −1 when the difference is not one object's (score, tag)
 * @param what     what differs: recorded versus replayed
 */
public record Divergence(long tick, int objectId, String what) {

    @Override
    public String toString() {
        return "tick " + tick + (objectId >= 0 ? ", object " + objectId : "") + ": " + what;
    }
}
