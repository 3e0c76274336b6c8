package org.smas.vision;

import static org.assertj.core.api.Assertions.assertThat;

import java.net.InetSocketAddress;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import java.util.concurrent.CopyOnWriteArrayList;
import org.awaitility.Awaitility;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;
import org.smas.auth.Session;
import org.smas.auth.SessionSigner;
import org.smas.protocol.Channel;
import org.smas.protocol.CodedAction;
import org.smas.protocol.GameState;
import org.smas.protocol.GameStateChange;
import org.smas.protocol.Message;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.SeenObject;
import org.smas.protocol.VisionFrame;
import org.smas.protocol.VisionSubscription;
import org.smas.transport.UdpTransport;

class VisionSystemTest {
    private static final Duration WAIT = Duration.ofSeconds(10);
    private final List<AutoCloseable> open = new ArrayList<>();

    @AfterEach
    void closeAll() throws Exception {
        for (int i = open.size() - 1; i >= 0; i--) {
            open.get(i).close();
        }
    }

    private <T extends AutoCloseable> T keep(T c) {
        open.add(c);
        return c;
    }

    private static void await(Callable<Boolean> condition) {
        Awaitility.await().pollInterval(Duration.ofMillis(5)).atMost(WAIT).until(condition);
    }

    private static VisionFrame frame(long tag) {
        List<SeenObject> objects = new ArrayList<>();
        for (int id = ObjectIds.BALL; id <= ObjectIds.EAST_LAST; id++) {
            objects.add(new SeenObject(id, ObjectIds.flagOf(id), id * 0.1, -id * 0.05, id * 0.3));
        }
        return new VisionFrame(tag, 0, 1, objects, tag, -1, GameState.RUNNING, false);
    }

    private VisionSystem vision(VisionOptions options) throws Exception {
        return keep(VisionSystem.start(options));
    }

    private static VisionOptions loopback() {
        return VisionOptions.defaults().withBind("127.0.0.1", 0);
    }

    private static InetSocketAddress endpoint(VisionSystem v) {
        return new InetSocketAddress("127.0.0.1", v.localPort());
    }

    @Test
    void subscribersGetEveryFrameStampedWithTheSendTime() throws Exception {
        VisionSystem v = vision(loopback().withSendTimeStamp(true, () -> 1_765_000_000_123_456L));
        List<VisionFrame> robot = new CopyOnWriteArrayList<>();
        List<VisionFrame> coach = new CopyOnWriteArrayList<>();
        VisionClient rcs = keep(VisionClient.start(VisionClientOptions.of(endpoint(v), Channel.RCS, 9)
                .withBind("127.0.0.1", 0), robot::add));
        VisionClient c = keep(VisionClient.start(VisionClientOptions.of(endpoint(v), Channel.COACH, 0)
                .withBind("127.0.0.1", 0), coach::add));
        await(() -> v.subscribers().size() == 2);
        assertThat(v.subscribers()).extracting(Subscriber::port).containsExactlyInAnyOrder(rcs.localPort(), c.localPort());
        Subscriber robotSub = v.subscribers().stream().filter(s -> s.port() == rcs.localPort()).findFirst().orElseThrow();
        assertThat(robotSub.robotId()).isEqualTo(9);
        assertThat(robotSub.channel()).isEqualTo(Channel.RCS);
        assertThat(robotSub.address().getHostAddress()).isEqualTo("127.0.0.1");

        for (long t = 1; t <= 20; t++) {
            v.publish(frame(t));
        }
        await(() -> robot.size() == 20 && coach.size() == 20);
        VisionFrame got = robot.get(19);
        VisionFrame sent = frame(20);
        assertThat(got.objects()).isEqualTo(sent.objects());
        assertThat(got.tick()).isEqualTo(20);
        assertThat(got.sentMicros()).isEqualTo(1_765_000_000_123_456L);
        assertThat(coach).isEqualTo(robot);
        assertThat(rcs.latest()).isEqualTo(got);
        assertThat(v.stats().framesPublished()).isEqualTo(20);
        assertThat(v.stats().datagramsSent()).isEqualTo(40);
    }

    @Test
    void aSendTimeTheCallerGaveIsKept() throws Exception {
        VisionSystem v = vision(loopback());
        List<VisionFrame> got = new CopyOnWriteArrayList<>();
        keep(VisionClient.start(VisionClientOptions.of(endpoint(v), Channel.RCS, 6).withBind("127.0.0.1", 0), got::add));
        await(() -> v.subscribers().size() == 1);
        VisionFrame f = frame(1);
        VisionFrame stamped = new VisionFrame(f.tag(), f.scoreWest(), f.scoreEast(), f.objects(), f.tick(), 42, f.state(),
                true);
        v.publish(stamped);
        await(() -> got.size() == 1);
        assertThat(got.get(0)).isEqualTo(stamped);
    }

    @Test
    void closingAClientUnsubscribesIt() throws Exception {
        VisionSystem v = vision(loopback());
        VisionClient c = VisionClient.start(VisionClientOptions.of(endpoint(v), Channel.RCS, 7)
                .withBind("127.0.0.1", 0), f -> { });
        await(() -> v.subscribers().size() == 1);
        c.close();
        await(() -> v.subscribers().isEmpty());
        assertThat(v.stats().unsubscriptions()).isEqualTo(1);
    }

    @Test
    void subscribersThatStopRenewingAreForgotten() throws Exception {
        VisionSystem v = vision(loopback().withSubscriberTimeout(Duration.ofMillis(300)));
        try (UdpTransport once = UdpTransport.bind("127.0.0.1", 0, null)) {
            once.send(new VisionSubscription(Channel.COACH, 1, once.localPort(), 0, true), endpoint(v));
            await(() -> v.subscribers().size() == 1);
            // publishing is what looks for expired subscribers
            Awaitility.await().pollInterval(Duration.ofMillis(20)).atMost(WAIT).until(() -> {
                v.publish(frame(1));
                return v.subscribers().isEmpty();
            });
            assertThat(v.stats().expired()).isEqualTo(1);
        }
    }

    @Test
    void aClientStartedBeforeTheVisionSystemSubscribesOnceItIsUp() throws Exception {
        int port;
        try (UdpTransport probe = UdpTransport.bind("127.0.0.1", 0, null)) {
            port = probe.localPort();
        }
        List<VisionFrame> got = new CopyOnWriteArrayList<>();
        VisionClient c = keep(VisionClient.start(VisionClientOptions.of(new InetSocketAddress("127.0.0.1", port),
                        Channel.RCS, 8).withBind("127.0.0.1", 0)
                .withIntervals(Duration.ofMillis(100), Duration.ofMillis(300)), got::add));
        VisionSystem v = vision(VisionOptions.defaults().withBind("127.0.0.1", port));
        await(() -> v.subscribers().size() == 1);
        v.publish(frame(1));
        await(() -> got.size() == 1);
        // and it keeps renewing while frames flow
        long before = c.subscriptionsSent();
        Awaitility.await().pollInterval(Duration.ofMillis(50)).atMost(WAIT).until(() -> {
            v.publish(frame(2));
            return c.subscriptionsSent() >= before + 2;
        });
    }

    @Test
    void framesAlsoGoToTheExtraTarget() throws Exception {
        List<Message> lan = new CopyOnWriteArrayList<>();
        UdpTransport listener = keep(UdpTransport.bind("127.0.0.1", 0, (m, s) -> lan.add(m)));
        VisionSystem v = vision(loopback().withExtraTarget(new InetSocketAddress("127.0.0.1", listener.localPort()), null));
        v.publish(frame(5));
        v.publishMessage(new GameStateChange(6, GameState.PAUSED));
        await(() -> lan.size() == 2);
        assertThat(((VisionFrame) lan.get(0)).tag()).isEqualTo(5);
        assertThat(lan.get(1)).isEqualTo(new GameStateChange(6, GameState.PAUSED));
    }

    @Test
    void otherMessagesReachTheirHandlerAndGarbageIsOnlyCounted() throws Exception {
        List<Message> others = new CopyOnWriteArrayList<>();
        VisionSystem v = vision(loopback().withOtherMessages((m, s) -> others.add(m)));
        try (UdpTransport peer = UdpTransport.bind("127.0.0.1", 0, null)) {
            peer.sendEncoded("rubbish".getBytes(java.nio.charset.StandardCharsets.US_ASCII), endpoint(v));
            peer.send(new CodedAction(3, 6, 0), endpoint(v));
            await(() -> others.size() == 1);
            assertThat(others).containsExactly(new CodedAction(3, 6, 0));
            assertThat(v.stats().transport().malformed()).isEqualTo(1);
            assertThat(v.subscribers()).isEmpty();
        }
    }

    @Test
    void aFullSubscriberTableRefusesNewcomers() throws Exception {
        VisionSystem v = vision(loopback().withMaxSubscribers(1));
        try (UdpTransport peer = UdpTransport.bind("127.0.0.1", 0, null)) {
            peer.send(new VisionSubscription(Channel.RCS, 1, 50001, 6, true), endpoint(v));
            peer.send(new VisionSubscription(Channel.RCS, 2, 50002, 7, true), endpoint(v));
            await(() -> v.stats().refused() == 1);
            assertThat(v.subscribers()).extracting(Subscriber::port).containsExactly(50001);
        }
    }

    @Test
    void clientsReceiveGameStateChangesThroughTheirOtherHandler() throws Exception {
        VisionSystem v = vision(loopback());
        List<Message> others = new CopyOnWriteArrayList<>();
        keep(VisionClient.start(VisionClientOptions.of(endpoint(v), Channel.COACH, 0).withBind("127.0.0.1", 0)
                .withOtherMessages((m, s) -> others.add(m)), f -> { }));
        await(() -> v.subscribers().size() == 1);
        v.publishMessage(new GameStateChange(2, GameState.ENDED));
        await(() -> others.size() == 1);
        assertThat(others).containsExactly(new GameStateChange(2, GameState.ENDED));
    }

    @Test
    void optionsAreChecked() {
        org.assertj.core.api.Assertions.assertThatThrownBy(() -> VisionOptions.defaults().withMaxSubscribers(0))
                .isInstanceOf(IllegalArgumentException.class);
        org.assertj.core.api.Assertions.assertThatThrownBy(() -> VisionClientOptions.of(
                new InetSocketAddress("127.0.0.1", 1), Channel.RCS, 4)).hasMessageContaining("robot id");
        org.assertj.core.api.Assertions.assertThatThrownBy(() -> VisionClientOptions.of(
                        new InetSocketAddress("127.0.0.1", 1), Channel.RCS, 6)
                .withIntervals(Duration.ofSeconds(2), Duration.ofSeconds(1))).isInstanceOf(IllegalArgumentException.class);
    }

    @Test
    void multicastFramesReachAClientThatJoinedTheGroupOnTheLoopbackInterface() throws Exception {
        java.net.NetworkInterface lo = java.net.NetworkInterface.getByInetAddress(java.net.InetAddress.getLoopbackAddress());
        java.net.InetAddress group = java.net.InetAddress.getByName("239.255.77.13");
        int port;
        try (UdpTransport probe = UdpTransport.bind("127.0.0.1", 0, null)) {
            port = probe.localPort();
        }
        List<VisionFrame> got = new CopyOnWriteArrayList<>();
        VisionClient c = keep(VisionClient.start(VisionClientOptions.multicast(group, port, lo, Channel.RCS, 6), got::add));
        VisionSystem v = vision(loopback().withExtraTarget(new InetSocketAddress(group, port), lo));
        Awaitility.await().pollInterval(Duration.ofMillis(20)).atMost(WAIT).until(() -> {
            v.publish(frame(1));
            return !got.isEmpty();
        });
        assertThat(got.get(0).tag()).isEqualTo(1);
        assertThat(c.subscriptionsSent()).isZero();
        assertThat(v.subscribers()).isEmpty();
    }

    @Test
    void framesFromAnyoneButTheVisionEndpointAreDroppedAndCounted() throws Exception {
        VisionSystem v = vision(loopback());
        List<VisionFrame> got = new CopyOnWriteArrayList<>();
        VisionClient rcs = keep(VisionClient.start(VisionClientOptions.of(endpoint(v), Channel.RCS, 9)
                .withBind("127.0.0.1", 0), got::add));
        await(() -> v.subscribers().size() == 1);
        UdpTransport stranger = keep(UdpTransport.bind("127.0.0.1", 0, null));
        InetSocketAddress target = new InetSocketAddress("127.0.0.1", rcs.localPort());
        for (int i = 0; i < 50; i++) {
            stranger.send(frame(1000 + i), target);
        }
        await(() -> rcs.droppedNotFromVision() == 50);
        v.publish(frame(1));
        await(() -> got.size() == 1);
        assertThat(got).extracting(VisionFrame::tag).containsExactly(1L);
        assertThat(rcs.framesReceived()).isEqualTo(1);
    }

    /** The vision system and its clients under a team secret: signed frames, and subscriptions that must be signed. */
    @org.junit.jupiter.api.Nested
    class WithATeamSecret {
        private static final org.smas.auth.TeamSecret SECRET = org.smas.auth.TeamSecret.of("team-7-secret");

        private VisionSystem signedVision(Session session) throws Exception {
            return keep(VisionSystem.start(VisionOptions.defaults().withBind("127.0.0.1", 0)
                    .withSessions(new SessionSigner(SECRET, session))));
        }

        private static VisionClientOptions client(VisionSystem v, int robot) {
            return VisionClientOptions.of(v.localAddress(), Channel.RCS, robot).withBind("127.0.0.1", 0)
                    .withIntervals(Duration.ofMillis(100), Duration.ofMillis(300)).withSecret(SECRET);
        }

        @Test
        void aClientWithTheSecretTakesSignedFramesAndItsSubscriptionNamesItsRobot() throws Exception {
            Session session = Session.fresh();
            VisionSystem v = signedVision(session);
            List<VisionFrame> got = new CopyOnWriteArrayList<>();
            List<Session> sessions = new CopyOnWriteArrayList<>();
            VisionClient c = keep(VisionClient.start(client(v, 8), got::add, sessions::add));
            await(() -> !v.subscribers().isEmpty());
            // its first subscription is not signed (it does not know the session yet): it names no robot
            assertThat(v.subscribers().get(0).robotId()).isZero();
            // one frame per poll, as the simulator sends them, until the client has subscribed again, signed
            java.util.concurrent.atomic.AtomicLong tag = new java.util.concurrent.atomic.AtomicLong();
            await(() -> {
                v.publish(frame(tag.incrementAndGet()));
                return v.subscribers().get(0).robotId() == 8;
            });
            await(() -> !sessions.isEmpty());
            assertThat(sessions).containsExactly(session);
            assertThat(c.session()).isEqualTo(session);
            assertThat(got.get(0).auth()).isNotNull();
            assertThat(c.framesRefused().values()).allMatch(n -> n == 0);
        }

        @Test
        void aClientFollowsARestartedVisionSystemOnTheSamePortFromItsFirstFrame() throws Exception {
            Session first = new Session(1_000, org.smas.auth.Hmac.nonce());
            VisionSystem v1 = VisionSystem.start(VisionOptions.defaults().withBind("127.0.0.1", 0)
                    .withSessions(new SessionSigner(SECRET, first)));
            int port = v1.localPort();
            List<Session> sessions = new CopyOnWriteArrayList<>();
            VisionClient c = keep(VisionClient.start(client(v1, 9), f -> { }, sessions::add));
            java.util.concurrent.atomic.AtomicLong tag = new java.util.concurrent.atomic.AtomicLong();
            await(() -> {
                v1.publish(frame(tag.incrementAndGet()));
                return !v1.subscribers().isEmpty() && v1.subscribers().get(0).robotId() == 9;
            });
            v1.close();
            // the restarted one: same port, a later session; the client's renewals reach it while no frames come
            Session second = new Session(2_000, org.smas.auth.Hmac.nonce());
            VisionSystem v2 = keep(VisionSystem.start(VisionOptions.defaults().withBind("127.0.0.1", port)
                    .withSessions(new SessionSigner(SECRET, second))));
            await(() -> {
                v2.publish(frame(tag.incrementAndGet() % 3 + 1));
                return !v2.subscribers().isEmpty() && v2.subscribers().get(0).robotId() == 9;
            });
            assertThat(sessions).containsExactly(first, second);
            assertThat(c.session()).isEqualTo(second);
            assertThat(v2.badSubscriptions()).as("no subscription signed for the old session reached it").isZero();
        }

        @Test
        void anUnsignedSubscriptionCountsForNothingAndCannotTouchASignedOne() throws Exception {
            VisionSystem v = signedVision(Session.fresh());
            try (UdpTransport stranger = UdpTransport.bind("127.0.0.1", 0, null)) {
                for (int i = 0; i < 5; i++) {
                    stranger.send(new VisionSubscription(Channel.RCS, i + 1, 50_000 + i, 9, true),
                            v.localAddress());
                }
                await(() -> v.unauthenticatedSubscriptions() == 5);
                // they get frames like a viewer, but name no robot: they cannot start a match or claim one
                assertThat(v.subscribers()).hasSize(5).allMatch(s -> s.robotId() == 0);
                // one with a made-up AU gets frames too (it may be a subscriber of a restarted simulator), nothing more
                stranger.send(new VisionSubscription(Channel.RCS, 9, 50_100, 9, true)
                        .withAuth(new org.smas.protocol.ActionAuth(1, 1, "0123456789abcdef01234567")), v.localAddress());
                await(() -> v.badSubscriptions() == 1);
                assertThat(v.subscribers()).hasSize(6).allMatch(s -> s.robotId() == 0);
            }
        }

        @Test
        void framesThatAreNotSignedForTheLatestSessionAreDroppedByCause() throws Exception {
            {
                List<VisionFrame> got = new CopyOnWriteArrayList<>();
                List<InetSocketAddressHolder> subscriber = new CopyOnWriteArrayList<>();
                UdpTransport visionSide = keep(UdpTransport.bind("127.0.0.1", 0, (m, sender) -> {
                    if (m instanceof VisionSubscription s && subscriber.isEmpty()) {
                        subscriber.add(new InetSocketAddressHolder(
                                new java.net.InetSocketAddress(sender.getAddress(), s.port())));
                    }
                }));
                VisionClient c = keep(VisionClient.start(VisionClientOptions.of(visionSide.localAddress(), Channel.RCS, 7)
                        .withBind("127.0.0.1", 0).withSecret(SECRET), got::add));
                await(() -> !subscriber.isEmpty());
                var to = subscriber.get(0).address();
                Session old = new Session(1_000, org.smas.auth.Hmac.nonce());
                Session now = new Session(2_000, org.smas.auth.Hmac.nonce());
                SessionSigner oldSim = new SessionSigner(SECRET, old);
                SessionSigner sim = new SessionSigner(SECRET, now);
                SessionSigner stranger = new SessionSigner(org.smas.auth.TeamSecret.of("another-secret"), new Session(3_000,
                        org.smas.auth.Hmac.nonce()));
                visionSide.send(sim.sign(frame(10)), to);
                await(() -> got.size() == 1);
                visionSide.send(frame(11), to);                                     // unsigned
                visionSide.send(stranger.sign(frame(1_000_000)), to);               // another secret
                VisionFrame altered = sim.sign(frame(12));
                visionSide.send(new VisionFrame(12, 5, 0, altered.objects(), 12, -1, GameState.RUNNING, false,
                        altered.auth()), to);                                        // altered score
                visionSide.send(oldSim.sign(frame(13)), to);                        // an earlier run
                visionSide.send(sim.sign(frame(10)), to);                           // a replay
                await(() -> c.framesRefused().values().stream().mapToLong(Long::longValue).sum() == 5);
                assertThat(c.framesRefused()).containsEntry("unsigned", 1L).containsEntry("bad_mac", 2L)
                        .containsEntry("old_session", 1L).containsEntry("replayed", 1L);
                visionSide.send(sim.sign(frame(14)), to);
                await(() -> got.size() == 2);
                assertThat(got).extracting(VisionFrame::tag).containsExactly(10L, 14L);
            }
        }

        private record InetSocketAddressHolder(java.net.InetSocketAddress address) {
        }
    }
}
