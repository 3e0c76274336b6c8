package org.smas.protocol;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import net.jqwik.api.Arbitrary;
import org.junit.jupiter.api.Test;

/** One codec shared by several threads: each thread's scratch buffers stay its own. */
class CodecConcurrencyTest {
    @Test
    void manyThreadsRoundTripThroughOneCodec() throws Exception {
        ProtocolCodec codec = new ProtocolCodec();
        Arbitrary<Message> messages = MessageArbitraries.messages();
        List<Message> sample = messages.sampleStream().limit(400).toList();
        ExecutorService pool = Executors.newFixedThreadPool(4);
        try {
            List<Future<Integer>> results = new ArrayList<>();
            for (int t = 0; t < 4; t++) {
                int offset = t;
                results.add(pool.submit(() -> {
                    int ok = 0;
                    for (int i = 0; i < 5_000; i++) {
                        Message m = sample.get((i * 7 + offset * 101) % sample.size());
                        String text = codec.encode(m);
                        if (codec.decode(text).equals(m)) {
                            ok++;
                        }
                    }
                    return ok;
                }));
            }
            for (Future<Integer> f : results) {
                assertThat(f.get()).isEqualTo(5_000);
            }
        } finally {
            pool.shutdownNow();
        }
    }
}
