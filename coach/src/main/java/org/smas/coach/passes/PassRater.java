package org.smas.coach.passes;

import org.smas.coach.world.WorldModel;

/**
 * What one pass policy makes of a §4 pattern match, one class a policy (as Sumatra's pass raters): whether the pass
 * from the carrier to the receiver is made, and whether their keeper in its goal area counts in the §4 triangles.
 * {@link PassPolicy} gives each {@code --pass-policy} name its rater.
 */
interface PassRater {

    /** Whether their keeper standing in its goal area is left out of the §4 triangles. */
    boolean exemptsKeeper();

    /** Whether the pass the §4 pattern allows from the carrier to the receiver (our slots) is made. */
    boolean worthwhile(WorldModel world, int carrierSlot, int receiverSlot);

    /**
     * Whether a pass the §4 pattern does not allow is made all the same, from the carrier to the receiver (our slots):
     * none under the design's rule.
     */
    default boolean openPass(WorldModel world, int carrierSlot, int receiverSlot) {
        return false;
    }
}
