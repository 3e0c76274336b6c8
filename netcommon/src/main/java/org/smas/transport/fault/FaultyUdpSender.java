package org.smas.transport.fault;

import java.net.InetSocketAddress;
import org.smas.protocol.Message;
import org.smas.transport.UdpTransport;

/**
 * Outbound faults on a UDP socket: messages reach {@link UdpTransport#send} or {@link UdpTransport#sendEncoded}
 * through a {@link FaultInjector} running on the socket's own event loop. A lost datagram counts as sent, as
 * on a real network.
 */
public final class FaultyUdpSender {
    private final UdpTransport udp;
    private final FaultInjector faults;

    public FaultyUdpSender(UdpTransport udp, FaultInjector faults) {
        this.udp = udp;
        this.faults = faults;
    }

    /** Faults from {@code spec} and {@code seed}, delays on the socket's event loop. */
    public static FaultyUdpSender over(UdpTransport udp, FaultSpec spec, long seed) {
        return new FaultyUdpSender(udp, new FaultInjector(spec, seed, udp.executor()));
    }

    public boolean send(Message message, InetSocketAddress to) {
        if (!udp.isOpen()) {
            return false;
        }
        faults.submit(() -> udp.send(message, to));
        return true;
    }

    /** As {@link UdpTransport#sendEncoded}: the array must not change afterwards. */
    public boolean sendEncoded(byte[] ascii, InetSocketAddress to) {
        if (!udp.isOpen()) {
            return false;
        }
        faults.submit(() -> udp.sendEncoded(ascii, to));
        return true;
    }

    public FaultInjector faults() {
        return faults;
    }

    public UdpTransport transport() {
        return udp;
    }
}
