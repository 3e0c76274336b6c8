package org.smas.transport;

import static org.assertj.core.api.Assertions.assertThat;
import static org.awaitility.Awaitility.await;

import java.net.InetSocketAddress;
import java.nio.charset.StandardCharsets;
import java.time.Duration;
import java.util.List;
import java.util.SplittableRandom;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.smas.protocol.CodedAction;
import org.smas.protocol.Heartbeat;
import org.smas.protocol.Message;
import org.smas.protocol.RobotAction;

class UdpTransportTest {
    private final List<Message> received = new CopyOnWriteArrayList<>();
    private final List<InetSocketAddress> senders = new CopyOnWriteArrayList<>();
    private UdpTransport receiver;
    private UdpTransport sender;

    @AfterEach
    void close() {
        if (receiver != null) {
            receiver.close();
        }
        if (sender != null) {
            sender.close();
        }
    }

    private void open(MessageHandler handler) throws Exception {
        receiver = UdpTransport.bind("127.0.0.1", 0, handler);
        sender = UdpTransport.bind("127.0.0.1", 0, null);
    }

    private InetSocketAddress target() {
        return new InetSocketAddress("127.0.0.1", receiver.localPort());
    }

    @Test
    void deliversDecodedMessagesWithTheSenderAddress() throws Exception {
        open((m, s) -> {
            received.add(m);
            senders.add(s);
        });
        RobotAction action = new RobotAction(7, 9, 0.5477148459690647, 1.0, 11, 420, 7);
        assertThat(sender.send(action, target())).isTrue();
        assertThat(sender.send(new Heartbeat(7, 8), target())).isTrue();
        await().atMost(Duration.ofSeconds(5)).until(() -> received.size() == 2);
        assertThat(received).containsExactly(action, new Heartbeat(7, 8));
        assertThat(senders.get(0).getPort()).isEqualTo(sender.localPort());
        assertThat(receiver.stats().received()).isEqualTo(2);
        assertThat(sender.stats().sent()).isEqualTo(2);
    }

    @Test
    void oneEncodedMessageGoesToEveryTargetInOneGoWithItsBytesForADatagramHandler() throws Exception {
        List<String> texts = new CopyOnWriteArrayList<>();
        DatagramHandler raw = new DatagramHandler() {
            @Override
            public void onDatagram(Message m, InetSocketAddress s, byte[] text, int length) {
                received.add(m);
                texts.add(new String(text, 0, length, StandardCharsets.US_ASCII));
            }

            @Override
            public void onMessage(Message m, InetSocketAddress s) {
                throw new AssertionError("a datagram handler gets the bytes");
            }
        };
        open(raw);
        try (UdpTransport second = UdpTransport.bind("127.0.0.1", 0, raw)) {
            byte[] bytes = "CH 7;TAG 3;HB;".getBytes(StandardCharsets.US_ASCII);
            InetSocketAddress[] both = {target(), new InetSocketAddress("127.0.0.1", second.localPort())};
            assertThat(sender.sendEncodedToAll(bytes, both)).isEqualTo(2);
            await().atMost(Duration.ofSeconds(5)).until(() -> received.size() == 2);
            assertThat(received).containsExactly(new Heartbeat(7, 3), new Heartbeat(7, 3));
            assertThat(texts).containsExactly("CH 7;TAG 3;HB;", "CH 7;TAG 3;HB;");
            assertThat(sender.stats().sent()).isEqualTo(2);
        }
    }

    @Test
    void aFloodOfGarbageNeverStopsValidTraffic() throws Exception {
        open((m, s) -> received.add(m));
        SplittableRandom rnd = new SplittableRandom(3);
        byte[][] garbage = {
                "garbage".getBytes(StandardCharsets.US_ASCII),
                "CH 3;TAG 1;HB;".getBytes(StandardCharsets.US_ASCII),                 // unknown channel
                "CH 7;TAG 1;ID 6 caf\u00e9 1 10;".getBytes(StandardCharsets.UTF_8),    // not ASCII
                ("CH 2;TAG 1;PD 1 " + "x".repeat(5000) + ";").getBytes(StandardCharsets.US_ASCII), // oversized
        };
        int rounds = 10;
        int validPerRound = 10;
        for (int r = 0; r < rounds; r++) {
            for (int i = 0; i < validPerRound; i++) {
                for (byte[] g : garbage) {
                    sender.sendEncoded(g, target());
                }
                byte[] noise = new byte[1 + rnd.nextInt(300)];
                for (int k = 0; k < noise.length; k++) {
                    noise[k] = (byte) rnd.nextInt(256);
                }
                sender.sendEncoded(noise, target());
                sender.send(new CodedAction(r * validPerRound + i, 6, 0), target());
            }
            int expected = (r + 1) * validPerRound;
            // pace the flood so the kernel's socket buffer never overflows: every datagram must arrive
            await().pollInterval(Duration.ofMillis(5)).atMost(Duration.ofSeconds(10)).until(() -> received.size() == expected);
        }
        assertThat(received).hasSize(rounds * validPerRound);
        for (int i = 0; i < received.size(); i++) {
            assertThat(received.get(i)).isEqualTo(new CodedAction(i, 6, 0));
        }
        TransportStats st = receiver.stats();
        int n = rounds * validPerRound;
        assertThat(st.unknownChannel()).isEqualTo(n);
        assertThat(st.oversized()).isEqualTo(n);
        assertThat(st.nonAscii()).isGreaterThanOrEqualTo(n);
        assertThat(st.inboundDropped()).isEqualTo(5L * n);
        assertThat(st.received()).isEqualTo(n);
    }

    @Test
    void aFailingHandlerIsCountedAndTheSocketKeepsWorking() throws Exception {
        AtomicInteger calls = new AtomicInteger();
        open((m, s) -> {
            if (calls.incrementAndGet() == 1) {
                throw new IllegalStateException("handler bug");
            }
            received.add(m);
        });
        sender.send(new Heartbeat(7, 1), target());
        await().atMost(Duration.ofSeconds(5)).until(() -> receiver.stats().handlerErrors() == 1);
        sender.send(new Heartbeat(7, 2), target());
        await().atMost(Duration.ofSeconds(5)).until(() -> received.size() == 1);
        assertThat(received).containsExactly(new Heartbeat(7, 2));
        assertThat(receiver.isOpen()).isTrue();
    }

    @Test
    void anEncodingErrorIsCountedNotThrownOnTheTransportThread() throws Exception {
        open((m, s) -> received.add(m));
        sender.send(new RobotAction(1, 6, Double.NaN, 1, 10, -1), target());
        await().atMost(Duration.ofSeconds(5)).until(() -> sender.stats().sendFailures() == 1);
        sender.send(new Heartbeat(7, 2), target());
        await().atMost(Duration.ofSeconds(5)).until(() -> received.size() == 1);
    }

    @Test
    void oneEncodingCanGoToManyPeers() throws Exception {
        open((m, s) -> received.add(m));
        List<Message> second = new CopyOnWriteArrayList<>();
        try (UdpTransport other = UdpTransport.bind("127.0.0.1", 0, (m, s) -> second.add(m))) {
            byte[] bytes = new org.smas.protocol.ProtocolCodec().encodeBytes(new Heartbeat(1, 5));
            sender.sendEncoded(bytes, target());
            sender.sendEncoded(bytes, new InetSocketAddress("127.0.0.1", other.localPort()));
            await().atMost(Duration.ofSeconds(5)).until(() -> received.size() == 1 && second.size() == 1);
            assertThat(second).isEqualTo(received);
        }
    }

    @Test
    void bindingATakenPortFailsWithAnIoException() throws Exception {
        open((m, s) -> { });
        org.assertj.core.api.Assertions.assertThatThrownBy(() -> UdpTransport.bind("127.0.0.1", receiver.localPort(), null))
                .isInstanceOf(java.io.IOException.class).hasMessageContaining("cannot bind");
    }
}
