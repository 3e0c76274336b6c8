package org.smas.sim.net;

import java.util.Set;
import org.smas.protocol.GameStateChange;
import org.smas.protocol.VisionFrame;

/** Where the engine's frames go: the vision system, or nowhere for a match without network. */
public interface FramePublisher {
    /** Nobody listens: frames are only counted by the engine. */
    FramePublisher NONE = new FramePublisher() {
        @Override
        public void publish(VisionFrame frame) {
        }

        @Override
        public Set<Integer> subscribedRobots() {
            return Set.of();
        }
    };

    /** Sends a frame to every subscriber; never blocks. */
    void publish(VisionFrame frame);

    /** Announces a game state change to every subscriber. */
    default void publishState(GameStateChange change) {
    }

    /** Ids of the robots whose controllers subscribed to frames. */
    Set<Integer> subscribedRobots();

    /** Datagrams that could not be sent. */
    default long sendFailures() {
        return 0;
    }
}
