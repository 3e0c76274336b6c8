package org.smas.vision;

import static org.assertj.core.api.Assertions.assertThat;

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
import org.smas.auth.TeamSecret;
import org.smas.protocol.Channel;
import org.smas.protocol.GameState;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.SeenObject;
import org.smas.protocol.VisionFrame;
import org.smas.protocol.VisionSubscription;
import org.smas.transport.UdpTransport;

/** The vision system and its clients under a team secret: signed frames, and subscriptions that must be signed. */
class AuthenticatedVisionTest {
    private static final Duration WAIT = Duration.ofSeconds(10);
    private static final TeamSecret SECRET = TeamSecret.of("team-7-secret");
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
            SessionSigner stranger = new SessionSigner(TeamSecret.of("another-secret"), new Session(3_000,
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
