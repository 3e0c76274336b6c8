package org.smas.transport;

import java.net.InetSocketAddress;
import org.smas.protocol.Message;

/** One TCP peer: one message per line. */
public interface TcpConnection {
    /** Queues a message; never blocks. Returns false (and counts a drop) when the bounded outbound queue is full. */
    boolean send(Message message);

    InetSocketAddress remoteAddress();

    boolean isOpen();

    void close();
}
