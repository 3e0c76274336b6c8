package org.smas.transport;

import io.netty.channel.ChannelPipeline;
import io.netty.channel.socket.SocketChannel;
import io.netty.handler.codec.LineBasedFrameDecoder;
import io.netty.handler.timeout.IdleStateHandler;
import java.util.concurrent.TimeUnit;
import java.util.function.Consumer;
import org.smas.protocol.ProtocolCodec;
import org.smas.transport.fault.FaultInjectionHandler;
import org.smas.transport.fault.FaultSpec;

/**
 * The handlers of one TCP connection, in order: idle detection, line framing (bounded), ASCII check,
 * message decoding, line encoding, keep-alive, the application, error accounting, and (with the {@code faults}
 * option) fault injection on writes.
 */
final class TcpPipeline {
    private TcpPipeline() {
    }

    static NettyTcpConnection install(SocketChannel ch, TcpOptions options, ProtocolCodec codec,
                                      TransportCounters counters, DropLog dropLog, ConnectionHandler handler,
                                      Consumer<NettyTcpConnection> onClosed) {
        NettyTcpConnection connection = new NettyTcpConnection(ch, counters, dropLog);
        ChannelPipeline p = ch.pipeline();
        long readIdle = options.idleTimeout().toMillis();
        long writeIdle = options.heartbeatInterval().toMillis();
        if (readIdle > 0 || writeIdle > 0) {
            p.addLast("idle", new IdleStateHandler(readIdle, writeIdle, 0, TimeUnit.MILLISECONDS));
        }
        p.addLast("framer", new LineBasedFrameDecoder(options.maxLineLength(), true, true));
        p.addLast("ascii", new AsciiLineDecoder(counters, dropLog));
        p.addLast("decoder", new TextMessageDecoder(codec, counters, dropLog));
        p.addLast("encoder", new LineMessageEncoder(codec));
        p.addLast("keepalive", new KeepAliveHandler(options.heartbeatChannel(), counters));
        p.addLast("dispatcher", new ConnectionDispatcher(connection, handler, counters, dropLog, onClosed));
        p.addLast("errors", new TcpErrorHandler(counters, dropLog));
        if (!options.faults().isNone()) {
            // at the tail: sees messages before the encoder; each connection gets its own fault sequence
            p.addLast("faults", new FaultInjectionHandler(options.faults(),
                    FaultSpec.streamSeed(options.faultsSeed(), String.valueOf(ch.remoteAddress()))));
        }
        return connection;
    }
}
