package org.smas.transport;

import io.netty.buffer.ByteBuf;
import org.smas.protocol.Message;
import org.smas.protocol.ProtocolCodec;
import org.smas.protocol.ProtocolException;

/** Decodes a received buffer in place (the codec refuses non-ASCII bytes), and excerpts bad input for logs. */
final class AsciiText {
    private AsciiText() {
    }

    /** Decodes the readable bytes of {@code buf}; {@code scratch} is used when the buffer has no array. */
    static Message decode(ProtocolCodec codec, ByteBuf buf, byte[][] scratch) throws ProtocolException {
        int n = buf.readableBytes();
        if (buf.hasArray()) {
            return codec.decode(buf.array(), buf.arrayOffset() + buf.readerIndex(), n);
        }
        if (scratch[0].length < n) {
            scratch[0] = new byte[Math.max(n, scratch[0].length * 2)];
        }
        buf.getBytes(buf.readerIndex(), scratch[0], 0, n);
        return codec.decode(scratch[0], 0, n);
    }

    /** A short printable excerpt of bad input for a log line. */
    static String excerpt(ByteBuf buf) {
        int n = Math.min(buf.readableBytes(), 60);
        StringBuilder sb = new StringBuilder(n + 3);
        for (int i = 0; i < n; i++) {
            int b = buf.getByte(buf.readerIndex() + i) & 0xFF;
            sb.append(b >= 0x20 && b < 0x7F ? (char) b : '?');
        }
        if (buf.readableBytes() > n) {
            sb.append("...");
        }
        return sb.toString();
    }
}
