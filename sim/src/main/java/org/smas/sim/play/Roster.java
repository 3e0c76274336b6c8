package org.smas.sim.play;

import java.util.function.IntFunction;

/** The pilots of a match by robot id; remote robots get a {@link RelayedPilot} their owner feeds. */
public interface Roster extends IntFunction<Pilot> {

    /** The relayed pilot of a remote robot once the match is built, or {@code null} for a built-in one. */
    RelayedPilot relayed(int robotId);

    /**
     * The team that plays {@code side} inside the simulator when the match's setup calls it remote (a TeamBots team:
     * {@code teambots:CLASS}), so that records and logs name it; {@code null} when the setup's name is the whole story.
     */
    default String hostedTeam(org.smas.protocol.Side side) {
        return null;
    }

    /** Builds the roster of a match. */
    @FunctionalInterface
    interface Factory {
        Roster create(MatchSetup setup, java.nio.file.Path fclDirOrNull);
    }
}
