package org.smas.sim;

import static org.assertj.core.api.Assertions.assertThat;
import static org.awaitility.Awaitility.await;

import java.net.InetSocketAddress;
import java.time.Duration;
import java.util.concurrent.atomic.AtomicInteger;
import org.junit.jupiter.api.Test;
import org.smas.protocol.ActionOp;
import org.smas.protocol.Channel;
import org.smas.protocol.GameState;
import org.smas.protocol.RobotAction;
import org.smas.protocol.VisionFrame;
import org.smas.protocol.VisionSubscription;
import org.smas.sim.play.TeamKind;
import org.smas.transport.UdpTransport;

/** A headless real-time match kicks off after a second of answered waiting frames, or after the limit. */
class KickOffWarmUpTest {

    @Test
    void kicksOffAfterASecondOfFramesAnsweredInARow() {
        KickOffWarmUp w = new KickOffWarmUp();
        for (int i = 0; i < KickOffWarmUp.FRAMES - 1; i++) {
            assertThat(w.ready(true)).isFalse();
        }
        assertThat(w.ready(false)).as("a missed answer starts the count again").isFalse();
        for (int i = 0; i < KickOffWarmUp.FRAMES - 1; i++) {
            assertThat(w.ready(true)).isFalse();
        }
        assertThat(w.ready(true)).isTrue();
    }

    @Test
    void robotsThatDoNotAnswerWaitingFramesHoldTheKickOffOnlyUpToTheLimit() {
        KickOffWarmUp w = new KickOffWarmUp();
        for (int i = 0; i < KickOffWarmUp.LIMIT - 1; i++) {
            assertThat(w.ready(false)).isFalse();
        }
        assertThat(w.ready(false)).isTrue();
        w.restart();
        assertThat(w.ready(false)).as("a robot left: the wait starts over").isFalse();
    }

    @Test
    void aRealTimeMatchKicksOffOnceTheRobotHasAnsweredASecondOfWaitingFrames() throws Exception {
        SimConfig config = SimConfig.builder().headless(true)
                .game(new SimConfig.Game(3, 1, 25, ClockMode.REALTIME, TeamKind.REMOTE, TeamKind.DMOD, null))
                .anyLoopbackPorts().outputs(null, null).waits(250, 100, 1).build();
        AtomicInteger waitingAnswered = new AtomicInteger();
        AtomicInteger waitingBeforeKickOff = new AtomicInteger(-1);
        UdpTransport robot = null;
        try (Simulator sim = Simulator.open(config)) {
            InetSocketAddress actions = new InetSocketAddress("127.0.0.1", sim.actionPort());
            UdpTransport[] self = new UdpTransport[1];
            self[0] = UdpTransport.bind("127.0.0.1", 0, (m, from) -> {
                if (m instanceof VisionFrame f) {
                    if (f.state() == GameState.WAITING) {
                        waitingAnswered.incrementAndGet();
                    } else if (f.state() == GameState.RUNNING) {
                        waitingBeforeKickOff.compareAndSet(-1, waitingAnswered.get());
                    }
                    self[0].send(new RobotAction(f.tag(), 6, 0, 0, ActionOp.MOVE, -1), actions);
                }
            });
            robot = self[0];
            robot.send(new VisionSubscription(Channel.RCS, 1, robot.localPort(), 6, true),
                    new InetSocketAddress("127.0.0.1", sim.visionPort()));
            sim.engine().launch();
            await().atMost(Duration.ofSeconds(10)).until(() -> waitingBeforeKickOff.get() >= 0);
            assertThat(waitingBeforeKickOff.get()).isGreaterThanOrEqualTo(KickOffWarmUp.FRAMES);
            assertThat(sim.engine().latency().count()).as("waiting frames' answers are no response times of the match")
                    .isLessThan(waitingBeforeKickOff.get());
        } finally {
            if (robot != null) {
                robot.close();
            }
        }
    }

    @Test
    void aRealTimeMatchWaitingForNoRobotKicksOffAtOnce() throws Exception {
        SimConfig config = SimConfig.builder().headless(true)
                .game(new SimConfig.Game(3, 1, 25, ClockMode.REALTIME, TeamKind.REMOTE, TeamKind.DMOD, null))
                .anyLoopbackPorts().outputs(null, null).waits(250, 100, 0).build();
        try (Simulator sim = Simulator.open(config)) {
            MatchEngine engine = sim.engine();
            engine.launch();
            await().atMost(Duration.ofSeconds(10)).until(() -> engine.state() != GameState.WAITING);
            assertThat(engine.counters().framesSent()).as("no second of waiting frames first")
                    .isLessThan(KickOffWarmUp.FRAMES / 2);
        }
    }
}
