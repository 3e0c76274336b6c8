package org.smas.coach.passes;

import org.smas.coach.world.WorldModel;

/** The design's policy (DESIGN.md §4): every pattern match is a pass, and every opponent counts in the triangles. */
final class DesignPass implements PassRater {

    @Override
    public boolean exemptsKeeper() {
        return false;
    }

    @Override
    public boolean worthwhile(WorldModel world, int carrierSlot, int receiverSlot) {
        return true;
    }
}
