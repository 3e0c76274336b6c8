package org.smas.coach;

import static org.assertj.core.api.Assertions.assertThat;
import static org.awaitility.Awaitility.await;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.io.OutputStream;
import java.net.DatagramSocket;
import java.net.InetAddress;
import java.net.Socket;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicReference;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.smas.protocol.DeclineReason;
import org.smas.protocol.Message;
import org.smas.protocol.PermitDecline;
import org.smas.protocol.PermitGrant;
import org.smas.protocol.PermitRequest;
import org.smas.protocol.ProtocolCodec;
import org.smas.protocol.ProtocolException;

/**
 * A real coach process ({@code java … org.smas.coach.CoachMain}) and six robot control systems reduced to
 * plain TCP clients writing protocol lines: five permits with distinct ids, one decline; a robot that drops
 * and reconnects within the grace period gets its own id back.
 */
@Tag("system")
@Timeout(value = 90, unit = TimeUnit.SECONDS)
class CoachProcessSystemTest {

    private static final Duration WAIT = Duration.ofSeconds(20);
    private static final Pattern LISTENING = Pattern.compile("coach listening on 127\\.0\\.0\\.1:(\\d+)");
    private static final ProtocolCodec CODEC = new ProtocolCodec();

    private final List<String> stdout = new CopyOnWriteArrayList<>();
    private final List<LineClient> clients = new ArrayList<>();
    private DatagramSocket silentVision;
    private Process coach;
    private Path log;
    private int port;

    @BeforeEach
    void startCoach() throws Exception {
        // a vision endpoint that exists but never sends: subscriptions land here harmlessly
        silentVision = new DatagramSocket(0, InetAddress.getLoopbackAddress());
        Path logs = Path.of(System.getProperty("smas.logs", "target/system-logs"));
        Files.createDirectories(logs);
        log = logs.resolve("coach-process.log");
        String classPath = System.getProperty("surefire.test.class.path", System.getProperty("java.class.path"));
        String java = Path.of(System.getProperty("java.home"), "bin", "java").toString();
        coach = new ProcessBuilder(java, "-cp", classPath, "org.smas.coach.CoachMain",
                "--port", "0", "--bind", "127.0.0.1",
                "--vision", "127.0.0.1:" + silentVision.getLocalPort(), "--sim", "127.0.0.1:40002",
                "--grace-ms", "10000")
                .redirectError(log.toFile())
                .start();
        Thread pump = new Thread(() -> {
            try (BufferedReader r = new BufferedReader(
                    new InputStreamReader(coach.getInputStream(), StandardCharsets.UTF_8))) {
                for (String line; (line = r.readLine()) != null; ) {
                    stdout.add(line);
                }
            } catch (IOException ignored) {
                // the process went away
            }
        }, "coach-stdout");
        pump.setDaemon(true);
        pump.start();
        AtomicReference<Integer> found = new AtomicReference<>();
        await().atMost(WAIT).until(() -> {
            for (String line : stdout) {
                Matcher m = LISTENING.matcher(line);
                if (m.find()) {
                    found.set(Integer.parseInt(m.group(1)));
                    return true;
                }
            }
            return !coach.isAlive();
        });
        assertThat(coach.isAlive()).as("coach process running; log in %s", log).isTrue();
        port = found.get();
    }

    @AfterEach
    void stopCoach() throws Exception {
        for (LineClient c : clients) {
            c.close();
        }
        if (coach != null && coach.isAlive()) {
            coach.destroy();
            if (!coach.waitFor(10, TimeUnit.SECONDS)) {
                coach.destroyForcibly().waitFor(10, TimeUnit.SECONDS);
            }
        }
        if (silentVision != null) {
            silentVision.close();
        }
    }

    @Test
    void fivePermitsOneDeclineAndTheSameIdBackAfterAReconnect() throws Exception {
        Set<Integer> ids = new HashSet<>();
        List<LineClient> granted = new ArrayList<>();
        for (int i = 0; i < 5; i++) {
            LineClient c = client();
            c.send(new PermitRequest(1, 0, "rcs-" + i, null));
            Message answer = c.awaitPermitAnswer();
            assertThat(answer).isInstanceOf(PermitGrant.class);
            ids.add(((PermitGrant) answer).robotId());
            granted.add(c);
        }
        assertThat(ids).containsExactlyInAnyOrder(6, 7, 8, 9, 10);

        LineClient sixth = client();
        sixth.send(new PermitRequest(1, 0, "rcs-5", null));
        assertThat(sixth.awaitPermitAnswer()).isInstanceOfSatisfying(PermitDecline.class,
                d -> assertThat(d.reason()).isEqualTo(DeclineReason.TEAM_FULL));

        LineClient dropped = granted.get(2);
        int droppedId = dropped.grantedId();
        dropped.close();
        await().atMost(WAIT).until(() -> Files.readString(log).contains("robot " + droppedId + " lost its connection"));

        // the id is reserved: a newcomer asking for any id is still turned away
        LineClient newcomer = client();
        newcomer.send(new PermitRequest(1, 0, "rcs-6", null));
        assertThat(newcomer.awaitPermitAnswer()).isInstanceOfSatisfying(PermitDecline.class,
                d -> assertThat(d.reason()).isEqualTo(DeclineReason.TEAM_FULL));

        LineClient back = client();
        back.send(new PermitRequest(2, droppedId, "rcs-2", null));
        assertThat(back.awaitPermitAnswer()).isInstanceOfSatisfying(PermitGrant.class,
                g -> assertThat(g.robotId()).isEqualTo(droppedId));

        // SIGTERM through the handle: Process.destroy() would also close our end of its stdout
        coach.toHandle().destroy();
        assertThat(coach.waitFor(20, TimeUnit.SECONDS)).isTrue();
        await().atMost(WAIT).alias("summary on stdout")
                .until(() -> stdout.stream().anyMatch(l -> l.contains("coach: permits")));
        assertThat(stdout).as("coach stdout").anyMatch(l -> l.contains("permits 6 granted, 2 declined"));
        assertThat(Files.readString(log)).contains("given back");
    }

    private LineClient client() throws IOException {
        LineClient c = new LineClient(port);
        clients.add(c);
        return c;
    }

    /** A robot control system's permit conversation over a plain socket, one protocol message per line. */
    private static final class LineClient implements AutoCloseable {
        private final Socket socket;
        private final OutputStream out;
        private final List<Message> received = new CopyOnWriteArrayList<>();

        LineClient(int port) throws IOException {
            socket = new Socket(InetAddress.getLoopbackAddress(), port);
            socket.setTcpNoDelay(true);
            out = socket.getOutputStream();
            Thread reader = new Thread(() -> {
                try (BufferedReader r = new BufferedReader(
                        new InputStreamReader(socket.getInputStream(), StandardCharsets.US_ASCII))) {
                    for (String line; (line = r.readLine()) != null; ) {
                        try {
                            received.add(CODEC.decode(line));
                        } catch (ProtocolException e) {
                            throw new IllegalStateException("coach sent a malformed line: " + line, e);
                        }
                    }
                } catch (IOException ignored) {
                    // closed
                }
            }, "line-client");
            reader.setDaemon(true);
            reader.start();
        }

        void send(Message m) throws IOException {
            out.write((CODEC.encode(m) + "\n").getBytes(StandardCharsets.US_ASCII));
            out.flush();
        }

        Message awaitPermitAnswer() {
            AtomicReference<Message> answer = new AtomicReference<>();
            await().atMost(WAIT).until(() -> {
                for (Message m : received) {
                    if (m instanceof PermitGrant || m instanceof PermitDecline) {
                        answer.set(m);
                        return true;
                    }
                }
                return false;
            });
            return answer.get();
        }

        int grantedId() {
            return ((PermitGrant) awaitPermitAnswer()).robotId();
        }

        @Override
        public void close() throws IOException {
            socket.close();
        }
    }
}
