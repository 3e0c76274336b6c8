package org.smas.sim.net;

import java.net.InetSocketAddress;
import java.util.List;
import java.util.Set;
import java.util.concurrent.atomic.LongAdder;
import org.smas.protocol.GameStateChange;
import org.smas.protocol.Message;
import org.smas.protocol.ProtocolCodec;
import org.smas.protocol.VisionFrame;
import org.smas.transport.fault.FaultStats;
import org.smas.transport.fault.FaultyUdpSender;
import org.smas.vision.Subscriber;
import org.smas.vision.VisionOptions;
import org.smas.vision.VisionSystem;

/**
 * Frames out with injected faults ({@code --faults}): the vision system still takes the subscriptions, but
 * every frame goes to each subscriber separately through a {@link FaultyUdpSender}, so each link loses,
 * delays, duplicates and reorders on its own. Frames are stamped with their send time before the faults, so
 * an injected delay shows in the response times like a slow network.
 */
public final class FaultyVisionPublisher implements FramePublisher {
    private static final long SUBSCRIBER_REFRESH_NANOS = 100_000_000L;

    private final VisionSystem vision;
    private final FaultyUdpSender out;
    private final ProtocolCodec codec = new ProtocolCodec();
    private final LongAdder sendFailures = new LongAdder();
    private volatile List<Subscriber> subscribers = List.of();
    private volatile long refreshedNanos;

    public FaultyVisionPublisher(VisionSystem vision, FaultyUdpSender out) {
        this.vision = vision;
        this.out = out;
    }

    @Override
    public void publish(VisionFrame frame) {
        VisionFrame f = frame.sentMicros() >= 0 ? frame : new VisionFrame(frame.tag(), frame.scoreWest(),
                frame.scoreEast(), frame.objects(), frame.tick(), VisionOptions.wallClockMicros(), frame.state(),
                frame.lockstep());
        sendToAll(f);
    }

    @Override
    public void publishState(GameStateChange change) {
        sendToAll(change);
    }

    private void sendToAll(Message m) {
        long now = System.nanoTime();
        if (now - refreshedNanos > SUBSCRIBER_REFRESH_NANOS) {
            subscribers = vision.subscribers();
            refreshedNanos = now;
        }
        List<Subscriber> targets = subscribers;
        if (targets.isEmpty()) {
            return;
        }
        byte[] bytes = codec.encodeBytes(m);
        for (Subscriber s : targets) {
            InetSocketAddress to = s.target();
            if (!out.sendEncoded(bytes, to)) {
                sendFailures.increment();
            }
        }
    }

    @Override
    public Set<Integer> subscribedRobots() {
        return new VisionPublisher(vision).subscribedRobots();
    }

    @Override
    public long sendFailures() {
        return sendFailures.sum() + out.transport().stats().sendFailures() + out.faults().stats().failed();
    }

    public FaultStats faultStats() {
        return out.faults().stats();
    }
}
