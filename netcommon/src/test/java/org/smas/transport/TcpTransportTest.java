package org.smas.transport;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.OutputStream;
import java.net.Socket;
import java.nio.charset.StandardCharsets;
import java.time.Duration;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.smas.protocol.Channel;
import org.smas.protocol.CoachInstruction;
import org.smas.protocol.CoordinationMode;
import org.smas.protocol.Endpoint;
import org.smas.protocol.Heartbeat;
import org.smas.protocol.Message;
import org.smas.protocol.PermitDecline;
import org.smas.protocol.PermitGrant;
import org.smas.protocol.PermitRequest;
import org.smas.protocol.PlayerInstruction;
import org.smas.protocol.Side;

class TcpTransportTest {
    private static final Duration WAIT = Duration.ofSeconds(10);

    private final List<Message> atServer = new CopyOnWriteArrayList<>();
    private final List<Message> atClient = new CopyOnWriteArrayList<>();
    private final List<String> events = new CopyOnWriteArrayList<>();
    private TcpServerTransport server;
    private TcpClientTransport client;

    @AfterEach
    void close() {
        if (client != null) {
            client.close();
        }
        if (server != null) {
            server.close();
        }
    }

    private ConnectionHandler recording(List<Message> into) {
        return new ConnectionHandler() {
            @Override
            public void onConnect(TcpConnection c) {
                events.add("connect");
            }

            @Override
            public void onMessage(TcpConnection c, Message m) {
                into.add(m);
            }

            @Override
            public void onDisconnect(TcpConnection c) {
                events.add("disconnect");
            }
        };
    }

    private static void await(java.util.concurrent.Callable<Boolean> condition) {
        org.awaitility.Awaitility.await().pollInterval(Duration.ofMillis(5)).atMost(WAIT).until(condition);
    }

    @Test
    void permitExchangeBothWays() throws Exception {
        PermitGrant grant = new PermitGrant(1, 8, Side.WEST, CoordinationMode.SYNCHRONIZED,
                new Endpoint("127.0.0.1", 40001), new Endpoint("127.0.0.1", 40002));
        server = TcpServerTransport.start("127.0.0.1", 0, new ConnectionHandler() {
            @Override
            public void onMessage(TcpConnection c, Message m) {
                atServer.add(m);
                c.send(grant);
                c.send(new CoachInstruction(2, -1, null, List.of(new PlayerInstruction(8, 0, 0))));
            }
        });
        client = TcpClientTransport.connect("127.0.0.1", server.localPort(), recording(atClient));
        assertThat(client.send(new PermitRequest(1, 0, "rcs-1", null))).isTrue();
        await(() -> atClient.size() == 2);
        assertThat(atServer).containsExactly(new PermitRequest(1, 0, "rcs-1", null));
        assertThat(atClient.get(0)).isEqualTo(grant);
        assertThat(server.connections()).hasSize(1);
        assertThat(events).containsExactly("connect");
        client.close();
        await(() -> server.connections().isEmpty());
        assertThat(events).containsExactly("connect", "disconnect");
    }

    @Test
    void garbageLinesOversizedLinesAndNonAsciiNeverStopValidLines() throws Exception {
        server = TcpServerTransport.start("127.0.0.1", 0, recording(atServer),
                TcpOptions.defaults().withMaxLineLength(256));
        try (Socket raw = new Socket("127.0.0.1", server.localPort())) {
            OutputStream out = raw.getOutputStream();
            StringBuilder flood = new StringBuilder();
            for (int i = 0; i < 100; i++) {
                flood.append("garbage ").append(i).append('\n');
                flood.append("CH 9;TAG 1;HB;\n");                       // unknown channel
                flood.append("x".repeat(1000)).append('\n');             // oversized line
                flood.append("\r\n \n");                                 // blank lines are ignored
                flood.append("CH 2;TAG ").append(i).append(";PD 1 ok;\r\n");  // valid, CRLF
            }
            out.write(flood.toString().getBytes(StandardCharsets.US_ASCII));
            out.write("CH 7;TAG 1;PQ 0;NM caf\u00e9;\n".getBytes(StandardCharsets.UTF_8)); // not ASCII
            out.write("CH 2;TAG 100;PD 1 ok".getBytes(StandardCharsets.US_ASCII));          // no final ';'
            out.write("\n".getBytes(StandardCharsets.US_ASCII));
            out.flush();
            await(() -> atServer.size() == 101);
        }
        for (int i = 0; i <= 100; i++) {
            assertThat(atServer.get(i)).isEqualTo(new PermitDecline(i, 1, "ok"));
        }
        TransportStats st = server.stats();
        assertThat(st.malformed()).isEqualTo(100);
        assertThat(st.unknownChannel()).isEqualTo(100);
        assertThat(st.oversized()).isEqualTo(100);
        assertThat(st.nonAscii()).isEqualTo(1);
        assertThat(st.received()).isEqualTo(101);
    }

    @Test
    void aFailingHandlerIsCountedAndTheConnectionStaysUp() throws Exception {
        AtomicInteger calls = new AtomicInteger();
        server = TcpServerTransport.start("127.0.0.1", 0, (ConnectionHandler) (c, m) -> {
            if (calls.incrementAndGet() == 1) {
                throw new IllegalStateException("handler bug");
            }
            atServer.add(m);
        });
        client = TcpClientTransport.connect("127.0.0.1", server.localPort(), recording(atClient));
        client.send(new PermitRequest(1, 0, null, null));
        client.send(new PermitRequest(2, 0, null, null));
        await(() -> atServer.size() == 1);
        assertThat(atServer).containsExactly(new PermitRequest(2, 0, null, null));
        assertThat(server.stats().handlerErrors()).isEqualTo(1);
        assertThat(client.isOpen()).isTrue();
    }

    @Test
    void idleConnectionsCloseAndHeartbeatsKeepThemAlive() throws Exception {
        server = TcpServerTransport.start("127.0.0.1", 0, recording(atServer),
                TcpOptions.defaults().withIdleTimeout(Duration.ofMillis(400)));
        client = TcpClientTransport.connect("127.0.0.1", server.localPort(), recording(atClient),
                TcpOptions.defaults().withHeartbeat(Duration.ofMillis(100), Channel.RCS));
        try (TcpClientTransport silent = TcpClientTransport.connect("127.0.0.1", server.localPort(),
                recording(new CopyOnWriteArrayList<>()))) {
            await(() -> !silent.isOpen());
            assertThat(server.stats().idleClosed()).isEqualTo(1);
        }
        org.awaitility.Awaitility.await().during(Duration.ofMillis(1200)).atMost(WAIT).until(client::isOpen);
        assertThat(client.stats().heartbeatsSent()).isGreaterThanOrEqualTo(5);
        // the application sees them too, with their own increasing tags
        await(() -> atServer.size() >= 5);
        for (int i = 0; i < 5; i++) {
            assertThat(atServer.get(i)).isEqualTo(new Heartbeat(Channel.RCS, i + 1));
        }
    }

    @Test
    void aPeerThatDoesNotReadFillsTheBoundedQueueAndSendsAreRefused() throws Exception {
        List<TcpConnection> accepted = new CopyOnWriteArrayList<>();
        server = TcpServerTransport.start("127.0.0.1", 0, new ConnectionHandler() {
            @Override
            public void onConnect(TcpConnection c) {
                accepted.add(c);
            }

            @Override
            public void onMessage(TcpConnection c, Message m) {
            }
        }, TcpOptions.defaults().withWaterMarks(8 * 1024, 16 * 1024));
        try (Socket raw = new Socket("127.0.0.1", server.localPort())) {
            await(() -> accepted.size() == 1);
            TcpConnection c = accepted.get(0);
            PermitDecline big = new PermitDecline(1, 1, "x".repeat(3000));
            int refused = 0;
            for (int i = 0; i < 200_000 && refused == 0; i++) {
                if (!c.send(big)) {
                    refused++;
                }
            }
            assertThat(refused).isEqualTo(1);
            assertThat(server.stats().outboundDropped()).isEqualTo(1);
            assertThat(c.isOpen()).isTrue();
            // once the peer reads again the queue drains and sending works again
            Thread reader = new Thread(() -> {
                try {
                    byte[] buf = new byte[65536];
                    while (raw.getInputStream().read(buf) > 0) {
                        // discard
                    }
                } catch (java.io.IOException ignored) {
                    // closed at the end of the test
                }
            });
            reader.setDaemon(true);
            reader.start();
            await(() -> c.send(new PermitDecline(2, 1, "again")));
        }
    }

    @Test
    void connectingToNothingFailsWithAnIoException() throws Exception {
        server = TcpServerTransport.start("127.0.0.1", 0, recording(atServer));
        int port = server.localPort();
        server.close();
        server = null;
        org.assertj.core.api.Assertions.assertThatThrownBy(() -> TcpClientTransport.connect("127.0.0.1", port,
                        recording(atClient)))
                .isInstanceOf(java.io.IOException.class).hasMessageContaining("cannot connect");
    }
}
