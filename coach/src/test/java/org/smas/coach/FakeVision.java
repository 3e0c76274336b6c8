package org.smas.coach;

import java.io.IOException;
import java.net.InetSocketAddress;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import org.smas.protocol.Endpoint;
import org.smas.protocol.VisionFrame;
import org.smas.protocol.VisionSubscription;
import org.smas.transport.UdpTransport;

/** A stand-in vision system on loopback: remembers subscribers, sends them the frames a test gives it. */
final class FakeVision implements AutoCloseable {
    private final Set<InetSocketAddress> subscribers = ConcurrentHashMap.newKeySet();
    private final UdpTransport udp;

    FakeVision() throws IOException {
        udp = UdpTransport.bind("127.0.0.1", 0, (m, sender) -> {
            if (m instanceof VisionSubscription s && s.subscribe()) {
                subscribers.add(new InetSocketAddress(sender.getAddress(), s.port()));
            }
        });
    }

    Endpoint endpoint() {
        return new Endpoint("127.0.0.1", udp.localPort());
    }

    int subscriberCount() {
        return subscribers.size();
    }

    void send(VisionFrame f) {
        for (InetSocketAddress a : subscribers) {
            udp.send(f, a);
        }
    }

    @Override
    public void close() {
        udp.close();
    }
}
