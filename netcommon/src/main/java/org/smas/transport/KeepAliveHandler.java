package org.smas.transport;

import io.netty.channel.ChannelDuplexHandler;
import io.netty.channel.ChannelHandlerContext;
import io.netty.handler.timeout.IdleState;
import io.netty.handler.timeout.IdleStateEvent;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;
import org.smas.protocol.Heartbeat;

/**
 * Acts on the idle events of an {@link io.netty.handler.timeout.IdleStateHandler}: writes a heartbeat after
 * write silence, closes the connection after read silence. Inbound heartbeats pass on to the application
 * like any message (it may track liveness with them); the heartbeats written here have their own tag
 * sequence per connection.
 */
final class KeepAliveHandler extends ChannelDuplexHandler {
    private static final Logger LOG = LoggerFactory.getLogger(KeepAliveHandler.class);

    private final int heartbeatChannel;
    private final TransportCounters counters;
    private long nextTag = 1;

    KeepAliveHandler(int heartbeatChannel, TransportCounters counters) {
        this.heartbeatChannel = heartbeatChannel;
        this.counters = counters;
    }

    @Override
    public void userEventTriggered(ChannelHandlerContext ctx, Object evt) {
        if (evt instanceof IdleStateEvent idle) {
            if (idle.state() == IdleState.READER_IDLE) {
                counters.idleClosed.increment();
                LOG.info("closing idle connection {}", ctx.channel().remoteAddress());
                ctx.close();
            } else if (idle.state() == IdleState.WRITER_IDLE) {
                counters.heartbeatsSent.increment();
                ctx.writeAndFlush(new Heartbeat(heartbeatChannel, nextTag++));
            }
            return;
        }
        ctx.fireUserEventTriggered(evt);
    }
}
