package org.smas.transport;

import io.netty.channel.Channel;
import io.netty.channel.EventLoopGroup;
import io.netty.channel.MultiThreadIoEventLoopGroup;
import io.netty.channel.nio.NioIoHandler;
import io.netty.util.concurrent.DefaultThreadFactory;
import java.util.concurrent.TimeUnit;

/** Event loop groups as Netty 4.2 recommends; daemon threads so a forgotten transport never keeps a JVM alive. */
final class IoGroups {
    private IoGroups() {
    }

    /**
     * Closes a channel and shuts its group down, waiting unless on one of the group's own threads. A second
     * call does nothing.
     */
    static void close(Channel channel, EventLoopGroup group) {
        if (group.isShuttingDown()) {
            return;
        }
        if (channel.eventLoop().inEventLoop()) {
            channel.close();
            group.shutdownGracefully(0, 1, TimeUnit.SECONDS);
            return;
        }
        channel.close().syncUninterruptibly();
        group.shutdownGracefully(0, 1, TimeUnit.SECONDS).syncUninterruptibly();
    }

    static EventLoopGroup create(String name, int threads) {
        return new MultiThreadIoEventLoopGroup(threads, new DefaultThreadFactory(name, true),
                NioIoHandler.newFactory());
    }
}
