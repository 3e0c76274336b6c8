package org.smas.transport.fault;

import static org.assertj.core.api.Assertions.assertThat;
import static org.awaitility.Awaitility.await;

import java.net.InetSocketAddress;
import java.time.Duration;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.Executors;
import java.util.concurrent.ScheduledExecutorService;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.smas.protocol.Heartbeat;
import org.smas.protocol.Message;
import java.nio.charset.StandardCharsets;
import org.smas.transport.ConnectionHandler;
import org.smas.transport.TcpClientTransport;
import org.smas.transport.TcpConnection;
import org.smas.transport.TcpOptions;
import org.smas.transport.TcpServerTransport;
import org.smas.transport.UdpOptions;
import org.smas.transport.UdpTransport;

class FaultAdaptersTest {

    @Test
    @Timeout(20)
    void udpSenderAndReceiverApplyTheirFaults() throws Exception {
        List<Message> got = new CopyOnWriteArrayList<>();
        try (UdpTransport rx = UdpTransport.bind("127.0.0.1", 0, (m, s) -> got.add(m));
             UdpTransport tx = UdpTransport.bind("127.0.0.1", 0, null)) {
            InetSocketAddress to = new InetSocketAddress("127.0.0.1", rx.localPort());
            FaultyUdpSender lossy = FaultyUdpSender.over(tx, FaultSpec.parse("loss=1"), 1);
            for (int i = 1; i <= 20; i++) {
                assertThat(lossy.send(new Heartbeat(7, i), to)).isTrue();
            }
            FaultyUdpSender late = FaultyUdpSender.over(tx, FaultSpec.parse("delay=10ms,dup=1"), 1);
            for (int i = 21; i <= 30; i++) {
                late.send(new Heartbeat(7, i), to);
            }
            await().atMost(Duration.ofSeconds(10)).until(() -> got.size() == 20);
            assertThat(got).allSatisfy(m -> assertThat(((Heartbeat) m).tag()).isBetween(21L, 30L));
            assertThat(lossy.faults().stats().lost()).isEqualTo(20);
            assertThat(late.faults().stats().duplicated()).isEqualTo(10);
        }

        List<Message> handled = new CopyOnWriteArrayList<>();
        ScheduledExecutorService loop = Executors.newSingleThreadScheduledExecutor();
        try {
            FaultyMessageHandler inbound = new FaultyMessageHandler((m, s) -> handled.add(m),
                    new FaultInjector(FaultSpec.parse("loss=0.5"), 3, loop));
            for (int i = 0; i < 1000; i++) {
                inbound.onMessage(new Heartbeat(7, i), null);
            }
            assertThat(handled.size()).isBetween(400, 600);
            assertThat(inbound.faults().stats().offered()).isEqualTo(1000);
        } finally {
            loop.shutdownNow();
        }
    }

    @Test
    @Timeout(20)
    void theTransportsFaultsOptionAppliesToEveryWrite() throws Exception {
        List<Message> got = new CopyOnWriteArrayList<>();
        try (UdpTransport rx = UdpTransport.bind("127.0.0.1", 0, (m, s) -> got.add(m));
             UdpTransport lossy = UdpTransport.bind("127.0.0.1", 0, null,
                     UdpOptions.defaults().withFaults(FaultSpec.parse("loss=1"), 1));
             UdpTransport twice = UdpTransport.bind("127.0.0.1", 0, null,
                     UdpOptions.defaults().withFaults(FaultSpec.parse("delay=5ms,dup=1"), 1))) {
            InetSocketAddress to = new InetSocketAddress("127.0.0.1", rx.localPort());
            for (int i = 1; i <= 10; i++) {
                lossy.send(new Heartbeat(7, i), to);
                lossy.sendEncoded(("CH 7;TAG " + i + ";HB;").getBytes(StandardCharsets.US_ASCII), to);
            }
            for (int i = 11; i <= 15; i++) {
                twice.send(new Heartbeat(7, i), to);
            }
            // an encoded buffer can be written only once: never duplicated
            twice.sendEncoded("CH 7;TAG 99;HB;".getBytes(StandardCharsets.US_ASCII), to);
            await().atMost(Duration.ofSeconds(10)).until(() -> got.size() == 11);
            assertThat(got).extracting(m -> ((Heartbeat) m).tag()).containsExactly(11L, 11L, 12L, 12L, 13L, 13L,
                    14L, 14L, 15L, 15L, 99L);
            assertThat(lossy.stats().sendFailures()).isZero();
        }

        List<Message> lines = new CopyOnWriteArrayList<>();
        try (TcpServerTransport server = TcpServerTransport.start("127.0.0.1", 0, new ConnectionHandler() {
                @Override
                public void onConnect(TcpConnection c) {
                    for (int i = 1; i <= 50; i++) {
                        c.send(new Heartbeat(2, i));
                    }
                }

                @Override
                public void onMessage(TcpConnection c, Message m) {
                }
            }, TcpOptions.defaults().withFaults(FaultSpec.parse("loss=0.5,delay=2ms,jitter=1ms"), 4));
             TcpClientTransport client = TcpClientTransport.connect("127.0.0.1", server.localPort(),
                     new ConnectionHandler() {
                         @Override
                         public void onMessage(TcpConnection c, Message m) {
                             lines.add(m);
                         }
                     })) {
            await().atMost(Duration.ofSeconds(10)).until(() -> lines.size() >= 10);
            await().during(Duration.ofMillis(300)).atMost(Duration.ofSeconds(5)).until(() -> true);
            assertThat(lines.size()).isBetween(10, 40);
            assertThat(lines).extracting(m -> ((Heartbeat) m).tag()).isSorted();
        }
    }

    @Test
    void aFaultyConnectionDropsBeforeWritingAndRefusesWhenClosed() {
        List<Message> written = new CopyOnWriteArrayList<>();
        boolean[] open = {true};
        TcpConnection real = new TcpConnection() {
            @Override
            public boolean send(Message message) {
                return written.add(message);
            }

            @Override
            public InetSocketAddress remoteAddress() {
                return new InetSocketAddress("127.0.0.1", 1);
            }

            @Override
            public boolean isOpen() {
                return open[0];
            }

            @Override
            public void close() {
                open[0] = false;
            }
        };
        ScheduledExecutorService loop = Executors.newSingleThreadScheduledExecutor();
        try {
            FaultyConnection c = new FaultyConnection(real, new FaultInjector(FaultSpec.parse("loss=1"), 1, loop));
            assertThat(c.send(new Heartbeat(2, 1))).isTrue();
            assertThat(written).isEmpty();
            c.close();
            assertThat(c.send(new Heartbeat(2, 2))).isFalse();
            assertThat(c.target()).isSameAs(real);
        } finally {
            loop.shutdownNow();
        }
    }
}
