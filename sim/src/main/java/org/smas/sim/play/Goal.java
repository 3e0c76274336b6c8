package org.smas.sim.play;

import org.smas.protocol.Side;

/** A goal: the tick whose step scored it and the side that scored. */
public record Goal(long tick, Side side) {
}
