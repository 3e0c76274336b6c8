package org.smas.sim.net;

import java.util.HashSet;
import java.util.Set;
import org.smas.protocol.GameStateChange;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.VisionFrame;
import org.smas.vision.Subscriber;
import org.smas.vision.VisionSystem;

/** Frames out through the {@link VisionSystem} the simulator hosts. */
public final class VisionPublisher implements FramePublisher {
    private final VisionSystem vision;

    public VisionPublisher(VisionSystem vision) {
        this.vision = vision;
    }

    @Override
    public void publish(VisionFrame frame) {
        vision.publish(frame);
    }

    @Override
    public void publishState(GameStateChange change) {
        vision.publishMessage(change);
    }

    @Override
    public Set<Integer> subscribedRobots() {
        Set<Integer> ids = new HashSet<>();
        for (Subscriber s : vision.subscribers()) {
            if (ObjectIds.isRobot(s.robotId())) {
                ids.add(s.robotId());
            }
        }
        return ids;
    }

    @Override
    public long sendFailures() {
        return vision.stats().sendFailures();
    }

    public VisionSystem vision() {
        return vision;
    }
}
