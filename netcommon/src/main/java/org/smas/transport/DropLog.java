package org.smas.transport;

import java.net.SocketAddress;
import java.util.concurrent.ConcurrentHashMap;
import org.slf4j.Logger;

/**
 * Rate-limited warnings about dropped input: at most one line per sender per interval, saying how many
 * more were suppressed, so a flood of garbage cannot flood the log (or slow the event loop).
 */
final class DropLog {
    private static final int MAX_SENDERS = 4096;

    private final Logger log;
    private final long intervalNanos;
    private final ConcurrentHashMap<String, long[]> bySender = new ConcurrentHashMap<>();

    DropLog(Logger log, long intervalNanos) {
        this.log = log;
        this.intervalNanos = intervalNanos;
    }

    void warn(SocketAddress sender, String what, String detail) {
        String key = String.valueOf(sender);
        long now = System.nanoTime();
        if (bySender.size() > MAX_SENDERS) {
            bySender.clear();
        }
        long[] state = bySender.computeIfAbsent(key, k -> new long[] {now - intervalNanos, 0});
        long suppressed;
        synchronized (state) {
            if (now - state[0] < intervalNanos) {
                state[1]++;
                return;
            }
            suppressed = state[1];
            state[0] = now;
            state[1] = 0;
        }
        if (suppressed > 0) {
            log.warn("{} from {}: {} ({} more from this sender suppressed)", what, key, detail, suppressed);
        } else {
            log.warn("{} from {}: {}", what, key, detail);
        }
    }
}
