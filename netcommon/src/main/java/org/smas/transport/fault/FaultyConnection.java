package org.smas.transport.fault;

import java.net.InetSocketAddress;
import org.smas.protocol.Message;
import org.smas.transport.TcpConnection;

/**
 * Outbound faults on a TCP connection. TCP loses no bytes, so a "lost" message is dropped before it is
 * written, and a delayed one is written later, in order unless the spec reorders it. A send the fault layer
 * takes counts as sent, as on a real network; a closed connection still refuses at once.
 */
final class FaultyConnection implements TcpConnection {
    private final TcpConnection target;
    private final FaultInjector faults;

    public FaultyConnection(TcpConnection target, FaultInjector faults) {
        this.target = target;
        this.faults = faults;
    }

    @Override
    public boolean send(Message message) {
        if (!target.isOpen()) {
            return false;
        }
        faults.submit(() -> target.send(message));
        return true;
    }

    @Override
    public InetSocketAddress remoteAddress() {
        return target.remoteAddress();
    }

    @Override
    public boolean isOpen() {
        return target.isOpen();
    }

    @Override
    public void close() {
        target.close();
    }

    /** The connection the messages are finally written to. */
    public TcpConnection target() {
        return target;
    }
}
