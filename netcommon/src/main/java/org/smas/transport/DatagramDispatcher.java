package org.smas.transport;

import io.netty.channel.ChannelHandlerContext;
import io.netty.channel.SimpleChannelInboundHandler;

/**
 * Hands decoded datagrams to the application (with their bytes to a {@link DatagramHandler}); an exception there is
 * counted and logged, never fatal.
 */
final class DatagramDispatcher extends SimpleChannelInboundHandler<ReceivedDatagram> {
    private final MessageHandler handler;
    private final TransportCounters counters;
    private final DropLog errorLog;

    DatagramDispatcher(MessageHandler handler, TransportCounters counters, DropLog errorLog) {
        super(ReceivedDatagram.class);
        this.handler = handler;
        this.counters = counters;
        this.errorLog = errorLog;
    }

    @Override
    protected void channelRead0(ChannelHandlerContext ctx, ReceivedDatagram msg) {
        counters.received.increment();
        try {
            if (handler instanceof DatagramHandler raw) {
                raw.onDatagram(msg.message(), msg.sender(), msg.text(), msg.length());
            } else {
                handler.onMessage(msg.message(), msg.sender());
            }
        } catch (RuntimeException | Error e) {
            if (e instanceof VirtualMachineError vme) {
                throw vme;
            }
            counters.handlerErrors.increment();
            errorLog.warn(msg.sender(), "handler failed on message", () -> e.toString());
        }
    }

    @Override
    public void exceptionCaught(ChannelHandlerContext ctx, Throwable cause) {
        // a UDP socket error (e.g. ICMP port unreachable) must not close the channel
        counters.handlerErrors.increment();
        errorLog.warn(ctx.channel().localAddress(), "UDP channel error", () -> cause.toString());
    }
}
