package org.smas.transport;

import static org.assertj.core.api.Assertions.assertThat;

import java.net.InetSocketAddress;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.atomic.AtomicLong;
import org.junit.jupiter.api.Test;

class DropLogTest {
    private final List<String> lines = new ArrayList<>();
    private final AtomicLong now = new AtomicLong(1_000);
    private final DropLog log = new DropLog(lines::add, 10_000, now::get);
    private final InetSocketAddress a = new InetSocketAddress("127.0.0.1", 1111);
    private final InetSocketAddress b = new InetSocketAddress("127.0.0.1", 2222);

    @Test
    void oneLinePerSenderPerIntervalWithTheSuppressedCount() {
        for (int i = 0; i < 50; i++) {
            int n = i;
            log.warn(a, "dropped datagram", () -> "bad " + n);
        }
        log.warn(b, "dropped datagram", () -> "other sender");
        assertThat(lines).hasSize(2);
        assertThat(lines.get(0)).contains("127.0.0.1:1111").contains("bad 0");
        assertThat(lines.get(1)).contains("127.0.0.1:2222");
        now.addAndGet(10_000);
        log.warn(a, "dropped datagram", () -> "later");
        assertThat(lines).hasSize(3);
        assertThat(lines.get(2)).contains("later").contains("49 more from this sender suppressed");
    }
}
