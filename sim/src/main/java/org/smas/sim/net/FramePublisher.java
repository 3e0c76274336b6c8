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

    /** Every frame to {@code a}, then to {@code b} (two teams' vision systems); subscribed robots of both. */
    static FramePublisher both(FramePublisher a, FramePublisher b) {
        return new FramePublisher() {
            @Override
            public void publish(VisionFrame frame) {
                a.publish(frame);
                b.publish(frame);
            }

            @Override
            public void publishState(GameStateChange change) {
                a.publishState(change);
                b.publishState(change);
            }

            @Override
            public Set<Integer> subscribedRobots() {
                Set<Integer> ids = new java.util.HashSet<>(a.subscribedRobots());
                ids.addAll(b.subscribedRobots());
                return ids;
            }

            @Override
            public long sendFailures() {
                return a.sendFailures() + b.sendFailures();
            }
        };
    }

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
