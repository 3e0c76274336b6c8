package org.smas.transport;

import io.netty.buffer.ByteBuf;

/** Copies a received buffer out for the codec (which refuses non-ASCII bytes), and excerpts bad input for logs. */
final class AsciiText {
    private AsciiText() {
    }

    /** Copies the readable bytes of {@code buf} to {@code scratch[0]} (grown when too small); returns how many. */
    static int copy(ByteBuf buf, byte[][] scratch) {
        int n = buf.readableBytes();
        if (scratch[0].length < n) {
            scratch[0] = new byte[Math.max(n, scratch[0].length * 2)];
        }
        buf.getBytes(buf.readerIndex(), scratch[0], 0, n);
        return n;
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
