package org.smas.transport;

import io.netty.buffer.ByteBuf;
import io.netty.channel.ChannelHandlerContext;
import io.netty.handler.codec.MessageToMessageDecoder;
import java.util.List;
import java.nio.charset.StandardCharsets;
import org.smas.protocol.ProtocolException.Kind;

/** One framed line → its text; blank lines are ignored, lines with non-ASCII bytes are counted and dropped. */
final class AsciiLineDecoder extends MessageToMessageDecoder<ByteBuf> {
    private final TransportCounters counters;
    private final DropLog dropLog;

    AsciiLineDecoder(TransportCounters counters, DropLog dropLog) {
        super(ByteBuf.class);
        this.counters = counters;
        this.dropLog = dropLog;
    }

    @Override
    protected void decode(ChannelHandlerContext ctx, ByteBuf line, List<Object> out) {
        if (isBlank(line)) {
            return;
        }
        int bad = firstNonAscii(line);
        if (bad >= 0) {
            counters.dropped(Kind.NON_ASCII);
            dropLog.warn(ctx.channel().remoteAddress(), "dropped line", () -> String.format(
                    "byte 0x%02X at column %d is not ASCII: %s", line.getByte(bad) & 0xFF, bad - line.readerIndex() + 1,
                    AsciiText.excerpt(line)));
            return;
        }
        out.add(line.toString(StandardCharsets.US_ASCII));
    }

    private static int firstNonAscii(ByteBuf b) {
        for (int i = b.readerIndex(); i < b.writerIndex(); i++) {
            if (b.getByte(i) < 0) {
                return i;
            }
        }
        return -1;
    }

    private static boolean isBlank(ByteBuf b) {
        for (int i = b.readerIndex(); i < b.writerIndex(); i++) {
            byte c = b.getByte(i);
            if (c != ' ' && c != '\t' && c != '\r') {
                return false;
            }
        }
        return true;
    }
}
