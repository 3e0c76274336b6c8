package EDU.gatech.cc.is.util;

import java.util.Enumeration;
import java.util.NoSuchElementException;

/** A live cursor over a {@link CircularBuffer} with its own read position; skips what the ring overwrote. */
public class CircularBufferEnumeration implements Enumeration<Object> {
    private final CircularBuffer buffer;
    private long next;

    CircularBufferEnumeration(CircularBuffer buffer, long start) {
        this.buffer = buffer;
        this.next = start;
    }

    @Override
    public boolean hasMoreElements() {
        return next < buffer.written();
    }

    @Override
    public Object nextElement() {
        next = Math.max(next, buffer.oldest());
        if (next >= buffer.written()) {
            throw new NoSuchElementException("no message waiting");
        }
        return buffer.at(next++);
    }
}
