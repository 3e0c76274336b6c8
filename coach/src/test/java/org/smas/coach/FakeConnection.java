package org.smas.coach;

import java.net.InetSocketAddress;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import org.smas.protocol.Message;
import org.smas.transport.TcpConnection;

/** A TCP connection that keeps what is sent to it; refuses sends beyond {@code capacity}. */
public final class FakeConnection implements TcpConnection {
    final List<Message> sent = new CopyOnWriteArrayList<>();
    private final InetSocketAddress remote;
    private final int capacity;
    private volatile boolean open = true;

    public FakeConnection(String host, int port) {
        this(host, port, Integer.MAX_VALUE);
    }

    public FakeConnection(String host, int port, int capacity) {
        this.remote = new InetSocketAddress(host, port);
        this.capacity = capacity;
    }

    @Override
    public boolean send(Message message) {
        if (!open || sent.size() >= capacity) {
            return false;
        }
        sent.add(message);
        return true;
    }

    @Override
    public InetSocketAddress remoteAddress() {
        return remote;
    }

    @Override
    public boolean isOpen() {
        return open;
    }

    @Override
    public void close() {
        open = false;
    }

    /** Every message sent so far, in order. */
    public List<Message> sent() {
        return sent;
    }

    public Message last() {
        return sent.get(sent.size() - 1);
    }
}
