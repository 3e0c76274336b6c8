package org.smas.transport;

import io.netty.channel.ChannelHandlerContext;
import io.netty.handler.codec.MessageToMessageDecoder;
import java.util.List;
import org.smas.protocol.ProtocolCodec;
import org.smas.protocol.ProtocolException;

/** One line's text → one {@link org.smas.protocol.Message}; refused texts are counted, logged and dropped. */
final class TextMessageDecoder extends MessageToMessageDecoder<String> {
    private final ProtocolCodec codec;
    private final TransportCounters counters;
    private final DropLog dropLog;

    TextMessageDecoder(ProtocolCodec codec, TransportCounters counters, DropLog dropLog) {
        super(String.class);
        this.codec = codec;
        this.counters = counters;
        this.dropLog = dropLog;
    }

    @Override
    protected void decode(ChannelHandlerContext ctx, String text, List<Object> out) {
        try {
            out.add(codec.decode(text));
        } catch (ProtocolException e) {
            counters.dropped(e.kind());
            dropLog.warn(ctx.channel().remoteAddress(), "dropped line", () -> e.getMessage() + ": "
                    + (text.length() > 60 ? text.substring(0, 60) + "..." : text));
        }
    }
}
