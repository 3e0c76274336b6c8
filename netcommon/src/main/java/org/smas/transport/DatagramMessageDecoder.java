package org.smas.transport;

import io.netty.channel.ChannelHandlerContext;
import io.netty.channel.socket.DatagramPacket;
import io.netty.handler.codec.MessageToMessageDecoder;
import java.util.List;
import org.smas.protocol.Message;
import org.smas.protocol.ProtocolCodec;
import org.smas.protocol.ProtocolException;
import org.smas.protocol.ProtocolException.Kind;

/**
 * One datagram → one {@link ReceivedDatagram} (the message, its sender and its bytes); anything else is counted,
 * logged (rate-limited) and dropped.
 */
final class DatagramMessageDecoder extends MessageToMessageDecoder<DatagramPacket> {
    private final ProtocolCodec codec;
    private final int maxSize;
    private final TransportCounters counters;
    private final DropLog dropLog;
    /** The datagram's bytes, handed on with its message; used only on this channel's event loop. */
    private final byte[][] scratch = {new byte[2048]};

    DatagramMessageDecoder(ProtocolCodec codec, int maxSize, TransportCounters counters, DropLog dropLog) {
        super(DatagramPacket.class);
        this.codec = codec;
        this.maxSize = maxSize;
        this.counters = counters;
        this.dropLog = dropLog;
    }

    @Override
    protected void decode(ChannelHandlerContext ctx, DatagramPacket packet, List<Object> out) {
        try {
            if (packet.content().readableBytes() > maxSize) {
                throw new ProtocolException(Kind.OVERSIZED, "datagram longer than " + maxSize + " bytes", 0,
                        maxSize + 1);
            }
            int n = AsciiText.copy(packet.content(), scratch);
            Message m = codec.decode(scratch[0], 0, n);
            out.add(new ReceivedDatagram(m, packet.sender(), scratch[0], n));
        } catch (ProtocolException e) {
            counters.dropped(e.kind());
            dropLog.warn(packet.sender(), "dropped datagram",
                    () -> e.getMessage() + ": " + AsciiText.excerpt(packet.content()));
        }
    }
}
