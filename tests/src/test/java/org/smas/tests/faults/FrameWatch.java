package org.smas.tests.faults;

import java.net.InetSocketAddress;
import java.util.concurrent.atomic.AtomicLong;
import org.smas.protocol.Channel;
import org.smas.protocol.GameState;
import org.smas.protocol.SeenObject;
import org.smas.protocol.VisionFrame;
import org.smas.vision.VisionClient;
import org.smas.vision.VisionClientOptions;

/** A viewer subscribed to the simulator's vision: what the match looks like from outside, frame by frame. */
final class FrameWatch implements AutoCloseable {
    private final VisionClient client;
    private final AtomicLong frames = new AtomicLong();
    private volatile VisionFrame latest;

    FrameWatch(int visionPort) throws java.io.IOException {
        client = VisionClient.start(VisionClientOptions.of(new InetSocketAddress("127.0.0.1", visionPort),
                Channel.COACH, 0).withBind("127.0.0.1", 0), f -> {
                    frames.incrementAndGet();
                    VisionFrame l = latest;
                    if (l == null || f.tick() >= l.tick()) {
                        latest = f;
                    }
                });
    }

    boolean running() {
        VisionFrame f = latest;
        return f != null && f.state() == GameState.RUNNING;
    }

    /** The newest simulator tick seen, or −1. */
    long tick() {
        VisionFrame f = latest;
        return f == null ? -1 : f.tick();
    }

    long frames() {
        return frames.get();
    }

    /** Where robot {@code id} is in the newest frame, as {x, y}, or null. */
    double[] position(int id) {
        VisionFrame f = latest;
        if (f == null) {
            return null;
        }
        SeenObject o = f.object(id);
        return o == null ? null : new double[] {o.x(), o.y()};
    }

    @Override
    public void close() {
        client.close();
    }
}
