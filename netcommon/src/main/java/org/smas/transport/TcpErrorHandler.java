package org.smas.transport;

import io.netty.channel.ChannelHandlerContext;
import io.netty.channel.ChannelInboundHandlerAdapter;
import io.netty.handler.codec.TooLongFrameException;
import java.io.IOException;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * Last handler of a TCP pipeline: an over-long line is counted and skipped (the frame decoder discards up to
 * the next newline), a socket error closes the connection, anything else is counted and logged. Nothing
 * here lets one bad peer disturb another.
 */
final class TcpErrorHandler extends ChannelInboundHandlerAdapter {
    private static final Logger LOG = LoggerFactory.getLogger(TcpErrorHandler.class);

    private final TransportCounters counters;
    private final DropLog dropLog;

    TcpErrorHandler(TransportCounters counters, DropLog dropLog) {
        this.counters = counters;
        this.dropLog = dropLog;
    }

    @Override
    public void exceptionCaught(ChannelHandlerContext ctx, Throwable cause) {
        if (cause instanceof TooLongFrameException) {
            counters.oversized.increment();
            dropLog.warn(ctx.channel().remoteAddress(), "dropped line", () -> cause.getMessage());
        } else if (cause instanceof IOException) {
            LOG.debug("connection {} failed: {}", ctx.channel().remoteAddress(), cause.toString());
            ctx.close();
        } else {
            counters.handlerErrors.increment();
            dropLog.warn(ctx.channel().remoteAddress(), "connection error", () -> cause.toString());
        }
    }
}
