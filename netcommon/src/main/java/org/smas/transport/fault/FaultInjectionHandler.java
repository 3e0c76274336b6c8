package org.smas.transport.fault;

import io.netty.channel.ChannelHandlerContext;
import io.netty.channel.ChannelOutboundHandlerAdapter;
import io.netty.channel.ChannelPromise;
import io.netty.util.ReferenceCountUtil;
import io.netty.util.ReferenceCounted;

/**
 * Outbound faults inside a Netty pipeline (a transport's {@code faults} option): each write is lost, delayed,
 * duplicated or reordered as the {@link FaultSpec} decides, with delays on the channel's own event loop. A lost
 * write completes its promise as if it had been sent (the network, not the sender, lost it). Buffers (already
 * encoded datagrams) can be written only once, so they are never duplicated. Placed at the tail end of the
 * pipeline, it sees the application's messages before they are encoded. One instance per channel.
 */
public final class FaultInjectionHandler extends ChannelOutboundHandlerAdapter {
    private final FaultSpec spec;
    private final long seed;
    private volatile FaultInjector faults;

    public FaultInjectionHandler(FaultSpec spec, long seed) {
        this.spec = spec;
        this.seed = seed;
    }

    @Override
    public void handlerAdded(ChannelHandlerContext ctx) {
        faults = new FaultInjector(spec, seed, ctx.executor());
    }

    @Override
    public void write(ChannelHandlerContext ctx, Object msg, ChannelPromise promise) {
        boolean buffer = msg instanceof ReferenceCounted;
        boolean[] written = {false};
        boolean kept = faults.submit(() -> {
            if (!written[0]) {
                written[0] = true;
                ctx.writeAndFlush(msg, promise);
            } else if (!buffer) {
                ctx.writeAndFlush(msg);
            }
        });
        if (!kept) {
            ReferenceCountUtil.release(msg);
            promise.trySuccess();
        }
    }

    /** What this channel's fault layer did so far. */
    public FaultStats stats() {
        FaultInjector f = faults;
        return f == null ? FaultStats.ZERO : f.stats();
    }
}
