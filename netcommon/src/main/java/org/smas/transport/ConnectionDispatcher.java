package org.smas.transport;

import io.netty.channel.ChannelHandlerContext;
import io.netty.channel.ChannelInboundHandlerAdapter;
import java.util.function.Consumer;
import org.smas.protocol.Message;

/**
 * Tells the application about one connection's life and messages. Exceptions from the application are
 * counted and logged, never fatal to the connection.
 */
final class ConnectionDispatcher extends ChannelInboundHandlerAdapter {
    private final NettyTcpConnection connection;
    private final ConnectionHandler handler;
    private final TransportCounters counters;
    private final DropLog errorLog;
    private final Consumer<NettyTcpConnection> onClosed;

    ConnectionDispatcher(NettyTcpConnection connection, ConnectionHandler handler, TransportCounters counters,
                         DropLog errorLog, Consumer<NettyTcpConnection> onClosed) {
        this.connection = connection;
        this.handler = handler;
        this.counters = counters;
        this.errorLog = errorLog;
        this.onClosed = onClosed;
    }

    @Override
    public void channelActive(ChannelHandlerContext ctx) {
        try {
            handler.onConnect(connection);
        } catch (RuntimeException e) {
            failed(ctx, "onConnect", e);
        }
        ctx.fireChannelActive();
    }

    @Override
    public void channelRead(ChannelHandlerContext ctx, Object msg) {
        if (!(msg instanceof Message m)) {
            ctx.fireChannelRead(msg);
            return;
        }
        counters.received.increment();
        try {
            handler.onMessage(connection, m);
        } catch (RuntimeException e) {
            failed(ctx, "onMessage", e);
        }
    }

    @Override
    public void channelInactive(ChannelHandlerContext ctx) {
        onClosed.accept(connection);
        try {
            handler.onDisconnect(connection);
        } catch (RuntimeException e) {
            failed(ctx, "onDisconnect", e);
        }
        ctx.fireChannelInactive();
    }

    private void failed(ChannelHandlerContext ctx, String where, RuntimeException e) {
        counters.handlerErrors.increment();
        errorLog.warn(ctx.channel().remoteAddress(), "connection handler " + where + " failed", () -> e.toString());
    }
}
