package org.smas.rcs;

import static org.assertj.core.api.Assertions.assertThat;
import static org.awaitility.Awaitility.await;

import java.io.IOException;
import java.net.InetSocketAddress;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Queue;
import java.util.concurrent.ConcurrentLinkedQueue;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicReference;

import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.smas.protocol.CoachInstruction;
import org.smas.protocol.CoordinationMode;
import org.smas.protocol.DeclineReason;
import org.smas.protocol.Endpoint;
import org.smas.protocol.GameState;
import org.smas.protocol.Message;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.PermitDecline;
import org.smas.protocol.PermitGrant;
import org.smas.protocol.PermitRequest;
import org.smas.protocol.PlayerInstruction;
import org.smas.protocol.RobotAction;
import org.smas.protocol.SeenObject;
import org.smas.protocol.Side;
import org.smas.protocol.Strategy;
import org.smas.protocol.VisionFrame;
import org.smas.protocol.VisionSubscription;
import org.smas.rcs.behaviour.FuzzyRules;
import org.smas.transport.ConnectionHandler;
import org.smas.transport.TcpConnection;
import org.smas.auth.Hmac;
import org.smas.auth.Session;
import org.smas.auth.SessionSigner;
import org.smas.transport.TcpServerTransport;
import org.smas.transport.UdpTransport;

/** One RCS against a fake coach (TCP), a fake vision system and a fake simulator (UDP), all on loopback. */
class RobotControlTest {
    private static final String HOST = "127.0.0.1";

    private final Queue<PermitRequest> requests = new ConcurrentLinkedQueue<>();
    private final List<TcpConnection> coachSide = new CopyOnWriteArrayList<>();
    private final AtomicReference<InetSocketAddress> subscriber = new AtomicReference<>();
    private final Queue<VisionSubscription> subscriptions = new ConcurrentLinkedQueue<>();
    private final List<RobotAction> actions = new CopyOnWriteArrayList<>();
    private volatile Message reply;
    /** When set, the fake coach answers every request through this (challenge–response tests). */
    private volatile java.util.function.Function<PermitRequest, Message> challengeWith;

    private UdpTransport vision;
    private UdpTransport sim;
    private TcpServerTransport coach;
    private RobotControl rcs;

    @BeforeEach
    void setUp() throws IOException {
        vision = UdpTransport.bind(HOST, 0, (m, sender) -> {
            if (m instanceof VisionSubscription s) {
                subscriptions.add(s);
                subscriber.set(new InetSocketAddress(sender.getAddress(), s.port()));
            }
        });
        sim = UdpTransport.bind(HOST, 0, (m, sender) -> {
            if (m instanceof RobotAction a) {
                actions.add(a);
            }
        });
        reply = grant(CoordinationMode.SYNCHRONIZED);
        coach = TcpServerTransport.start(HOST, 0, new ConnectionHandler() {
            @Override
            public void onConnect(TcpConnection c) {
                coachSide.add(c);
            }

            @Override
            public void onMessage(TcpConnection c, Message m) {
                if (m instanceof PermitRequest r) {
                    requests.add(r);
                    if (challengeWith != null) {
                        c.send(challengeWith.apply(r));
                        return;
                    }
                    c.send(reply);
                }
            }
        });
    }

    private PermitGrant grant(CoordinationMode mode) {
        return new PermitGrant(1, 8, Side.WEST, mode, new Endpoint(HOST, vision.localPort()),
                new Endpoint(HOST, sim.localPort()));
    }

    @AfterEach
    void tearDown() {
        if (rcs != null) {
            rcs.close();
        }
        if (coach != null) {
            coach.close();
        }
        vision.close();
        sim.close();
    }

    private void startRcs(Duration answerTimeout) throws IOException {
        RcsConfig config = RcsConfig.defaults(new Endpoint(HOST, coach.localPort())).withBindHost(HOST)
                .withName("test").withAnswerTimeout(answerTimeout).withBackoff(Duration.ofMillis(20), Duration.ofMillis(200));
        rcs = RobotControl.start(config, FuzzyRules.bundled());
        await().atMost(5, TimeUnit.SECONDS).until(() -> subscriber.get() != null);
    }

    private static VisionFrame frame(long tag, boolean lockstep, GameState state) {
        List<SeenObject> objects = new ArrayList<>();
        objects.add(new SeenObject(ObjectIds.BALL, ObjectIds.FLAG_BALL, 0.0, 0.0, 0));
        for (int id = ObjectIds.WEST_FIRST; id <= ObjectIds.EAST_LAST; id++) {
            double x = id <= ObjectIds.WEST_LAST ? -0.2 - 0.2 * (id - 6) : 0.2 + 0.2 * (id - 11);
            objects.add(new SeenObject(id, ObjectIds.flagOf(id), x, 0.3, 0));
        }
        return new VisionFrame(tag, 0, 0, objects, tag, -1, state, lockstep);
    }

    private void sendFrame(VisionFrame f) {
        vision.send(f, subscriber.get());
    }

    private static CoachInstruction answer(long frameTag) {
        return new CoachInstruction(frameTag, frameTag, null, List.of());
    }

    @Test
    void asksForAPermitSubscribesAndAnswersEveryFrameWithItsTag() throws IOException {
        startRcs(Duration.ofMillis(200));
        PermitRequest first = requests.peek();
        assertThat(first.wantedId()).isZero();
        assertThat(first.name()).isEqualTo("test");
        VisionSubscription sub = subscriptions.peek();
        assertThat(sub.robotId()).isEqualTo(8);
        assertThat(sub.subscribe()).isTrue();
        for (long t = 1; t <= 5; t++) {
            long tag = t;
            sendFrame(frame(tag, false, GameState.RUNNING));
            await().atMost(2, TimeUnit.SECONDS).until(() -> actions.stream().anyMatch(a -> a.tag() == tag));
        }
        assertThat(actions).allSatisfy(a -> {
            assertThat(a.robotId()).isEqualTo(8);
            assertThat(a.decisionMicros()).isNotNegative();
            assertThat(a.speed()).isBetween(0.0, 1.0);
        });
        assertThat(actions).extracting(RobotAction::tag).containsExactly(1L, 2L, 3L, 4L, 5L);
        assertThat(rcs.robotId()).isEqualTo(8);
        assertThat(rcs.stats().decisionHistogram().getTotalCount()).isEqualTo(5);
    }

    @Test
    void inLockstepAFrameWaitsForTheCoachsAnswer() throws IOException {
        startRcs(Duration.ofSeconds(30));
        await().atMost(2, TimeUnit.SECONDS).until(() -> rcs.coachConnected());
        sendFrame(frame(1, true, GameState.RUNNING));
        await().during(Duration.ofMillis(150)).atMost(1, TimeUnit.SECONDS).until(actions::isEmpty);
        coachSide.get(0).send(answer(1));
        await().atMost(2, TimeUnit.SECONDS).until(() -> actions.size() == 1);
        assertThat(actions.get(0).tag()).isEqualTo(1);
        // an answer that comes before its frame lets the frame go at once
        coachSide.get(0).send(answer(2));
        await().atMost(1, TimeUnit.SECONDS).until(() -> rcs.stats().instructions() == 2);
        sendFrame(frame(2, true, GameState.RUNNING));
        await().atMost(1, TimeUnit.SECONDS).until(() -> actions.size() == 2);
        assertThat(rcs.stats().answerTimeouts()).isZero();
    }

    @Test
    void inLockstepAMissingAnswerTimesOut() throws IOException {
        startRcs(Duration.ofMillis(100));
        await().atMost(2, TimeUnit.SECONDS).until(() -> rcs.coachConnected());
        sendFrame(frame(1, true, GameState.RUNNING));
        await().atMost(2, TimeUnit.SECONDS).until(() -> actions.size() == 1);
        assertThat(rcs.stats().answerTimeouts()).isEqualTo(1);
    }

    @Test
    void sequentialModeActsOnlyOnInstructions() throws IOException {
        reply = grant(CoordinationMode.SEQUENTIAL);
        startRcs(Duration.ofMillis(100));
        await().atMost(2, TimeUnit.SECONDS).until(() -> rcs.coachConnected());
        sendFrame(frame(1, false, GameState.RUNNING));
        await().during(Duration.ofMillis(300)).atMost(1, TimeUnit.SECONDS).until(actions::isEmpty);
        coachSide.get(0).send(new CoachInstruction(5, 1, null,
                List.of(new PlayerInstruction(8, Strategy.DRIVE_BALL, 0))));
        await().atMost(2, TimeUnit.SECONDS).until(() -> actions.size() == 1);
        assertThat(actions.get(0).tag()).isEqualTo(1);
    }

    @Test
    void losingTheCoachKeepsThePlayerPlayingAndItGetsItsIdBack() throws IOException {
        startRcs(Duration.ofMillis(200));
        await().atMost(2, TimeUnit.SECONDS).until(() -> rcs.coachConnected());
        coachSide.get(0).close();
        await().atMost(2, TimeUnit.SECONDS).until(() -> requests.size() >= 2);
        sendFrame(frame(7, true, GameState.RUNNING));
        await().atMost(2, TimeUnit.SECONDS).until(() -> actions.stream().anyMatch(a -> a.tag() == 7));
        assertThat(new ArrayList<>(requests).get(1).wantedId()).isEqualTo(8);
    }

    @Test
    void playsOnWhileTheCoachIsDown() throws IOException {
        startRcs(Duration.ofSeconds(30));
        await().atMost(2, TimeUnit.SECONDS).until(() -> rcs.coachConnected());
        coach.close();
        coach = null;
        await().atMost(2, TimeUnit.SECONDS).until(() -> !rcs.coachConnected());
        // lockstep frames are decided at once: nobody will answer them
        sendFrame(frame(3, true, GameState.RUNNING));
        await().atMost(2, TimeUnit.SECONDS).until(() -> actions.stream().anyMatch(a -> a.tag() == 3));
    }

    @Test
    void theEndOfTheMatchFinishesWithExitCodeZero() throws Exception {
        startRcs(Duration.ofMillis(200));
        sendFrame(frame(1, false, GameState.ENDED));
        assertThat(rcs.finished().get(2, TimeUnit.SECONDS)).isZero();
        // the last action's datagram may still be on its way when the RCS has finished
        await().atMost(2, TimeUnit.SECONDS).until(() -> !actions.isEmpty());
        assertThat(actions).hasSize(1);
    }

    @Test
    void aBadSecretGivesUp() throws Exception {
        reply = new PermitDecline(1, DeclineReason.BAD_SECRET, "wrong secret");
        RcsConfig config = RcsConfig.defaults(new Endpoint(HOST, coach.localPort())).withBindHost(HOST);
        rcs = RobotControl.start(config, FuzzyRules.bundled());
        assertThat(rcs.finished().get(5, TimeUnit.SECONDS)).isEqualTo(RobotControl.EXIT_REFUSED);
    }

    @Test
    void aFullTeamIsRetried() throws Exception {
        reply = new PermitDecline(1, DeclineReason.TEAM_FULL, null);
        RcsConfig config = RcsConfig.defaults(new Endpoint(HOST, coach.localPort())).withBindHost(HOST)
                .withBackoff(Duration.ofMillis(10), Duration.ofMillis(50));
        rcs = RobotControl.start(config, FuzzyRules.bundled());
        await().atMost(5, TimeUnit.SECONDS).until(() -> requests.size() >= 3);
        reply = grant(CoordinationMode.SYNCHRONIZED);
        await().atMost(5, TimeUnit.SECONDS).until(() -> rcs.robotId() == 8);
        assertThat(rcs.finished()).isNotDone();
    }

    @Test
    void withASecretItAnswersTheChallengeSignsEveryActionAndTakesFramesOnlyFromVision() throws IOException {
        org.smas.auth.TeamSecret secret = org.smas.auth.TeamSecret.of("team-7-secret");
        String coachNonce = org.smas.auth.Hmac.nonce();
        long epoch = 1_765_540_000_123L;
        challengeWith = r -> {
            if (r.proof() == null) {
                return new PermitDecline(1, DeclineReason.CHALLENGE, "answer the challenge", coachNonce);
            }
            assertThat(org.smas.auth.PermitAuth.answerIsRight(secret, coachNonce, r.nonce(), r.wantedId(), r.name(),
                    r.proof())).isTrue();
            PermitGrant g = grant(CoordinationMode.SYNCHRONIZED);
            return new PermitGrant(2, g.robotId(), g.side(), g.mode(), g.vision(), g.sim(),
                    new org.smas.protocol.GrantAuth(epoch,
                            org.smas.auth.PermitAuth.grantProof(secret, coachNonce, r.nonce(), 8, epoch)));
        };
        RcsConfig config = RcsConfig.defaults(new Endpoint(HOST, coach.localPort())).withBindHost(HOST)
                .withName("test").withSecret(secret.text()).withBackoff(Duration.ofMillis(20), Duration.ofMillis(200));
        rcs = RobotControl.start(config, FuzzyRules.bundled());
        await().atMost(5, TimeUnit.SECONDS).until(() -> subscriber.get() != null);
        assertThat(requests).hasSize(2).allSatisfy(r -> {
            assertThat(r.secret()).as("the secret never travels").isNull();
            assertThat(r.nonce()).hasSize(32);
        });
        // a stranger's frames are not taken
        try (UdpTransport stranger = UdpTransport.bind(HOST, 0, null)) {
            for (int i = 0; i < 20; i++) {
                stranger.send(frame(100 + i, false, GameState.RUNNING), subscriber.get());
            }
            await().atMost(2, TimeUnit.SECONDS).until(() -> rcs.framesRefused() == 20);
        }
        // nor frames from the vision endpoint that are not signed for a session
        for (int i = 0; i < 5; i++) {
            sendFrame(frame(200 + i, false, GameState.RUNNING));
        }
        await().atMost(2, TimeUnit.SECONDS).until(() -> rcs.framesRefusedByCause().get("unsigned") == 5);
        assertThat(actions).isEmpty();
        Session first = new Session(1_765_540_000_000L, Hmac.nonce());
        SessionSigner simulator = new SessionSigner(secret, first);
        org.smas.auth.ActionVerifier sim = new org.smas.auth.ActionVerifier(secret, first);
        for (long t = 1; t <= 3; t++) {
            long tag = t;
            sendFrame(simulator.sign(frame(tag, false, GameState.RUNNING)));
            await().atMost(2, TimeUnit.SECONDS).until(() -> actions.stream().anyMatch(a -> a.tag() == tag));
        }
        assertThat(actions).extracting(RobotAction::tag).containsExactly(1L, 2L, 3L);
        assertThat(actions).extracting(a -> sim.verify(a)).containsExactly(
                org.smas.auth.ActionVerifier.Verdict.NEW_PERMIT, org.smas.auth.ActionVerifier.Verdict.ACCEPTED,
                org.smas.auth.ActionVerifier.Verdict.ACCEPTED);
        assertThat(actions).extracting(a -> a.auth().counter()).containsExactly(1L, 2L, 3L);
        // the first genuine frame made it subscribe again, signed for the session
        await().atMost(2, TimeUnit.SECONDS).until(() -> subscriptions.stream().anyMatch(x -> x.auth() != null));

        // a restarted simulator: frame numbers start again; the answer to its first frame is signed for it
        Session second = new Session(first.start() + 60_000, Hmac.nonce());
        SessionSigner restarted = new SessionSigner(secret, second);
        org.smas.auth.ActionVerifier newSim = new org.smas.auth.ActionVerifier(secret, second);
        sendFrame(restarted.sign(frame(1, false, GameState.RUNNING)));
        await().atMost(2, TimeUnit.SECONDS).until(() -> actions.size() == 4);
        assertThat(newSim.verify(actions.get(3))).isEqualTo(org.smas.auth.ActionVerifier.Verdict.NEW_PERMIT);
        assertThat(sim.verify(actions.get(3))).as("not valid in the old session")
                .isEqualTo(org.smas.auth.ActionVerifier.Verdict.BAD_MAC);
        // the old run's frames (a replay with the simulator's address) are refused from then on
        sendFrame(simulator.sign(frame(4, false, GameState.RUNNING)));
        await().atMost(2, TimeUnit.SECONDS).until(() -> rcs.framesRefusedByCause().get("old_session") == 1);
        sendFrame(restarted.sign(frame(1, false, GameState.RUNNING)));
        await().atMost(2, TimeUnit.SECONDS).until(() -> rcs.framesRefusedByCause().get("replayed") == 1);
        assertThat(actions).hasSize(4);
    }

    @Test
    void aFrameNumberFarAheadDoesNotStallTheRobot() throws IOException {
        startRcs(Duration.ofMillis(200));
        await().atMost(5, TimeUnit.SECONDS).until(() -> rcs.robotId() == 8);
        sendFrame(frame(1, false, GameState.RUNNING));
        await().atMost(2, TimeUnit.SECONDS).until(() -> actions.size() == 1);
        // without a secret a forged frame from the vision address gets in; its huge number must not stall the robot
        sendFrame(frame(Long.MAX_VALUE / 2, false, GameState.RUNNING));
        await().atMost(2, TimeUnit.SECONDS).until(() -> actions.size() == 2);
        for (long t = 2; t <= 4; t++) {
            long tag = t;
            sendFrame(frame(tag, false, GameState.RUNNING));
            await().atMost(2, TimeUnit.SECONDS).until(() -> actions.stream().anyMatch(a -> a.tag() == tag));
        }
        assertThat(actions).extracting(RobotAction::tag).containsExactly(1L, Long.MAX_VALUE / 2, 2L, 3L, 4L);
    }
}
