package org.smas.sim.play;

import java.util.function.IntFunction;

/** The pilots of a match by robot id; remote robots get a {@link RelayedPilot} their owner feeds. */
public interface Roster extends IntFunction<Pilot> {

    /** The relayed pilot of a remote robot once the match is built, or {@code null} for a built-in one. */
    RelayedPilot relayed(int robotId);

    /** Builds the roster of a match. */
    @FunctionalInterface
    interface Factory {
        Roster create(MatchSetup setup, java.nio.file.Path fclDirOrNull);
    }
}
