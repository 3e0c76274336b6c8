package org.smas.transport;

import io.netty.channel.Channel;
import io.netty.channel.ChannelFutureListener;
import java.io.IOException;
import java.net.InetSocketAddress;
import org.smas.protocol.Message;

/** A {@link TcpConnection} over a Netty channel: sends never block, a full outbound queue refuses and counts. */
final class NettyTcpConnection implements TcpConnection {
    private final Channel channel;
    private final TransportCounters counters;
    private final ChannelFutureListener sendListener;

    NettyTcpConnection(Channel channel, TransportCounters counters, DropLog log) {
        this.channel = channel;
        this.counters = counters;
        this.sendListener = f -> {
            if (!f.isSuccess()) {
                counters.sendFailures.increment();
                // a peer that has gone (closed channel, reset, broken pipe: all IOExceptions) is a disconnect,
                // reported where the connection closes; only other failures on a live connection need a warning
                if (channel.isActive() && !(f.cause() instanceof IOException)) {
                    log.warn(channel.remoteAddress(), "send failed", () -> String.valueOf(f.cause()));
                }
            }
        };
    }

    @Override
    public boolean send(Message message) {
        if (!channel.isActive() || !channel.isWritable()) {
            counters.outboundDropped.increment();
            return false;
        }
        counters.sent.increment();
        channel.writeAndFlush(message).addListener(sendListener);
        return true;
    }

    @Override
    public InetSocketAddress remoteAddress() {
        return (InetSocketAddress) channel.remoteAddress();
    }

    public InetSocketAddress localAddress() {
        return (InetSocketAddress) channel.localAddress();
    }

    @Override
    public boolean isOpen() {
        return channel.isActive();
    }

    @Override
    public void close() {
        channel.close();
    }

    Channel channel() {
        return channel;
    }

    @Override
    public String toString() {
        return "TcpConnection[" + channel.remoteAddress() + "]";
    }
}
