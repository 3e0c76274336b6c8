package org.smas.transport;

import io.netty.buffer.ByteBuf;
import io.netty.channel.ChannelHandlerContext;
import io.netty.channel.socket.DatagramPacket;
import io.netty.handler.codec.MessageToMessageEncoder;
import java.util.List;
import org.smas.protocol.ProtocolCodec;
import org.smas.protocol.VisionFrame;

/** {@link AddressedMessage} → one datagram holding the message's canonical text (no line terminator). */
final class DatagramMessageEncoder extends MessageToMessageEncoder<AddressedMessage> {
    private final ProtocolCodec codec;

    DatagramMessageEncoder(ProtocolCodec codec) {
        super(AddressedMessage.class);
        this.codec = codec;
    }

    @Override
    protected void encode(ChannelHandlerContext ctx, AddressedMessage msg, List<Object> out) {
        ByteBuf buf = ctx.alloc().buffer(msg.message() instanceof VisionFrame ? 1024 : 128);
        try {
            codec.encodeTo(msg.message(), buf::writeBytes);
        } catch (RuntimeException e) {
            buf.release();
            throw e;
        }
        out.add(new DatagramPacket(buf, msg.address()));
    }
}
