package org.smas.transport;

import io.netty.buffer.ByteBuf;
import io.netty.channel.ChannelHandlerContext;
import io.netty.handler.codec.MessageToByteEncoder;
import org.smas.protocol.Message;
import org.smas.protocol.ProtocolCodec;

/** {@link Message} → its canonical text and {@code \n}: one message per line. */
final class LineMessageEncoder extends MessageToByteEncoder<Message> {
    private final ProtocolCodec codec;

    LineMessageEncoder(ProtocolCodec codec) {
        super(Message.class);
        this.codec = codec;
    }

    @Override
    protected void encode(ChannelHandlerContext ctx, Message msg, ByteBuf out) {
        codec.encodeTo(msg, out::writeBytes);
        out.writeByte('\n');
    }
}
