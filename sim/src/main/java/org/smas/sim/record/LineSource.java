package org.smas.sim.record;

import java.io.EOFException;
import java.io.IOException;
import java.io.Reader;

/** Reads lines and tells whether the last one was cut short (no line end): how a killed writer leaves a log. */
final class LineSource {
    private final Reader in;
    private final char[] buf = new char[1 << 16];
    private int pos;
    private int len;
    private boolean terminated = true;
    private long lineNumber;

    LineSource(Reader in) {
        this.in = in;
    }

    /** The next line without its terminator, or {@code null} at the end. */
    String next() throws IOException {
        StringBuilder sb = null;
        while (true) {
            if (pos == len) {
                try {
                    len = in.read(buf, 0, buf.length);
                } catch (EOFException e) {
                    // a compressed log cut off by a killed writer: its end is where the data stops
                    len = -1;
                }
                pos = 0;
                if (len <= 0) {
                    len = 0;
                    if (sb == null) {
                        return null;
                    }
                    terminated = false;
                    lineNumber++;
                    return sb.toString();
                }
            }
            int start = pos;
            while (pos < len && buf[pos] != '\n') {
                pos++;
            }
            if (sb == null) {
                sb = new StringBuilder(pos - start + 16);
            }
            sb.append(buf, start, pos - start);
            if (pos < len) {
                pos++;
                terminated = true;
                lineNumber++;
                int n = sb.length();
                if (n > 0 && sb.charAt(n - 1) == '\r') {
                    sb.setLength(n - 1);
                }
                return sb.toString();
            }
        }
    }

    /** Whether the line last returned ended with a line terminator. */
    boolean lastTerminated() {
        return terminated;
    }

    long lineNumber() {
        return lineNumber;
    }
}
