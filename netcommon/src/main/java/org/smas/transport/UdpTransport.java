package org.smas.transport;

import io.netty.bootstrap.Bootstrap;
import io.netty.buffer.ByteBuf;
import io.netty.buffer.Unpooled;
import io.netty.channel.Channel;
import io.netty.channel.ChannelFuture;
import io.netty.channel.ChannelFutureListener;
import io.netty.channel.ChannelInitializer;
import io.netty.channel.ChannelOption;
import io.netty.channel.EventLoop;
import io.netty.channel.EventLoopGroup;
import io.netty.channel.FixedRecvByteBufAllocator;
import io.netty.channel.WriteBufferWaterMark;
import io.netty.channel.socket.DatagramChannel;
import io.netty.channel.socket.DatagramPacket;
import java.io.IOException;
import java.net.InetSocketAddress;
import java.util.concurrent.RejectedExecutionException;
import java.util.concurrent.ScheduledExecutorService;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;
import org.smas.protocol.Message;
import org.smas.protocol.ProtocolCodec;
import org.smas.transport.fault.FaultInjectionHandler;

/**
 * A bound UDP socket: one message per datagram in both directions. Received datagrams are decoded on the
 * transport's thread and handed to the {@link MessageHandler}; malformed, oversized, non-ASCII and
 * unknown-channel datagrams are counted ({@link #stats()}) and logged at most once per sender per interval.
 * Sending never blocks: when the outbound queue is above its high water mark the message is dropped and
 * counted. Thread-safe.
 */
public final class UdpTransport implements AutoCloseable {
    private static final Logger LOG = LoggerFactory.getLogger(UdpTransport.class);

    private final EventLoopGroup group;
    private final DatagramChannel channel;
    private final TransportCounters counters;
    private final ChannelFutureListener sendListener;

    private UdpTransport(EventLoopGroup group, DatagramChannel channel, TransportCounters counters, DropLog sendLog) {
        this.group = group;
        this.channel = channel;
        this.counters = counters;
        this.sendListener = f -> {
            if (!f.isSuccess()) {
                counters.sendFailures.increment();
                sendLog.warn(channel.localAddress(), "send failed", () -> String.valueOf(f.cause()));
            }
        };
    }

    /** Binds {@code host:port} with default options (host {@code null} = every interface, port 0 = ephemeral). */
    public static UdpTransport bind(String host, int port, MessageHandler handler) throws IOException {
        return bind(host, port, handler, UdpOptions.defaults());
    }

    /** Binds {@code host:port}; {@code handler} may be {@code null} for a send-only socket (input is then ignored). */
    public static UdpTransport bind(String host, int port, MessageHandler handler, UdpOptions options)
            throws IOException {
        MessageHandler target = handler != null ? handler : (m, s) -> { };
        TransportCounters counters = new TransportCounters();
        long interval = options.dropLogInterval().toNanos();
        DropLog dropLog = new DropLog(LOG, interval);
        ProtocolCodec codec = new ProtocolCodec(Math.max(16, options.maxDatagramSize()));
        EventLoopGroup group = IoGroups.create("smas-udp", options.ioThreads());
        try {
            Bootstrap b = new Bootstrap()
                    .group(group)
                    .channel(IoGroups.datagramChannel())
                    .option(ChannelOption.SO_BROADCAST, options.broadcast())
                    .option(ChannelOption.SO_RCVBUF, options.receiveBuffer())
                    // one byte more than allowed, so that a longer datagram shows as oversized, not truncated
                    .option(ChannelOption.RECVBUF_ALLOCATOR,
                            new FixedRecvByteBufAllocator(options.maxDatagramSize() + 1))
                    .option(ChannelOption.WRITE_BUFFER_WATER_MARK,
                            new WriteBufferWaterMark(options.writeLowWater(), options.writeHighWater()))
                    .handler(new ChannelInitializer<DatagramChannel>() {
                        @Override
                        protected void initChannel(DatagramChannel ch) {
                            ch.pipeline()
                                    .addLast("decoder", new DatagramMessageDecoder(codec, options.maxDatagramSize(),
                                            counters, dropLog))
                                    .addLast("encoder", new DatagramMessageEncoder(codec))
                                    .addLast("dispatcher", new DatagramDispatcher(target, counters, dropLog));
                            if (!options.faults().isNone()) {
                                // at the tail: sees messages before the encoder, delays on this channel's loop
                                ch.pipeline().addLast("faults",
                                        new FaultInjectionHandler(options.faults(), options.faultsSeed()));
                            }
                        }
                    });
            if (options.networkInterface() != null) {
                b.option(ChannelOption.IP_MULTICAST_IF, options.networkInterface());
            }
            InetSocketAddress local = host == null ? new InetSocketAddress(port) : new InetSocketAddress(host, port);
            ChannelFuture bound = b.bind(local).awaitUninterruptibly();
            if (!bound.isSuccess()) {
                throw new IOException("cannot bind UDP " + local + ": " + bound.cause(), bound.cause());
            }
            DatagramChannel ch = (DatagramChannel) bound.channel();
            if (options.multicastGroup() != null) {
                ChannelFuture joined = options.networkInterface() != null
                        ? ch.joinGroup(new InetSocketAddress(options.multicastGroup(), ch.localAddress().getPort()),
                                options.networkInterface()).awaitUninterruptibly()
                        : ch.joinGroup(options.multicastGroup()).awaitUninterruptibly();
                if (!joined.isSuccess()) {
                    ch.close();
                    throw new IOException("cannot join multicast group " + options.multicastGroup()
                            + (options.networkInterface() != null ? " on " + options.networkInterface().getName() : "")
                            + ": " + joined.cause(), joined.cause());
                }
            }
            return new UdpTransport(group, ch, counters, dropLog);
        } catch (IOException | RuntimeException e) {
            IoGroups.release(group);
            if (e instanceof IOException io) {
                throw io;
            }
            throw new IOException("cannot bind UDP " + host + ":" + port + ": " + e, e);
        }
    }

    /** Queues a message for {@code to}; false when the outbound queue is full or the socket closed. */
    public boolean send(Message message, InetSocketAddress to) {
        if (!channel.isActive() || !channel.isWritable()) {
            counters.outboundDropped.increment();
            return false;
        }
        counters.sent.increment();
        channel.writeAndFlush(new AddressedMessage(message, to)).addListener(sendListener);
        return true;
    }

    /**
     * Queues an already encoded message (ASCII bytes, one message) for {@code to}. Lets a sender encode once
     * and send the same bytes to many peers; the array must not change afterwards.
     */
    public boolean sendEncoded(byte[] ascii, InetSocketAddress to) {
        if (!channel.isActive() || !channel.isWritable()) {
            counters.outboundDropped.increment();
            return false;
        }
        counters.sent.increment();
        channel.writeAndFlush(new DatagramPacket(Unpooled.wrappedBuffer(ascii), to)).addListener(sendListener);
        return true;
    }

    /**
     * Queues the same encoded message for every one of {@code targets} in one go: one hand-over to the socket's
     * thread and one flush (with epoll one {@code sendmmsg} call) instead of one each. The array must not change
     * afterwards. Returns how many were queued (all, or none when the queue is full or the socket closed).
     */
    public int sendEncodedToAll(byte[] ascii, InetSocketAddress[] targets) {
        if (targets.length == 0) {
            return 0;
        }
        if (!channel.isActive() || !channel.isWritable()) {
            counters.outboundDropped.add(targets.length);
            return 0;
        }
        EventLoop loop = channel.eventLoop();
        if (loop.inEventLoop()) {
            writeAll(ascii, targets);
        } else {
            try {
                loop.execute(() -> writeAll(ascii, targets));
            } catch (RejectedExecutionException e) { // the socket is closing
                counters.outboundDropped.add(targets.length);
                return 0;
            }
        }
        counters.sent.add(targets.length);
        return targets.length;
    }

    private void writeAll(byte[] ascii, InetSocketAddress[] targets) {
        ByteBuf bytes = Unpooled.wrappedBuffer(ascii);
        try {
            for (InetSocketAddress t : targets) {
                channel.write(new DatagramPacket(bytes.retainedDuplicate(), t)).addListener(sendListener);
            }
        } finally {
            bytes.release();
        }
        channel.flush();
    }

    public InetSocketAddress localAddress() {
        return channel.localAddress();
    }

    public int localPort() {
        return localAddress().getPort();
    }

    public boolean isOpen() {
        return channel.isActive();
    }

    public TransportStats stats() {
        return counters.snapshot();
    }

    /** The transport's own thread, for timers that belong with this socket (e.g. re-sending a subscription). */
    public ScheduledExecutorService executor() {
        return channel.eventLoop();
    }

    Channel channel() {
        return channel;
    }

    /** Closes the socket and its thread; waits for both unless called from the transport's own thread. */
    @Override
    public void close() {
        IoGroups.close(channel, group);
    }
}
