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

/** Real time: a remote robot that goes quiet is stopped by the failsafe and moves again when it resumes. */
class RealtimeFailsafeTest {

    @Test
    void aRobotWhoseActionsStopIsStoppedAndMovesAgainWhenTheyResume() throws Exception {
        SimConfig config = SimConfig.builder().headless(true)
                .game(new SimConfig.Game(3, 1, 25, ClockMode.REALTIME, TeamKind.REMOTE, TeamKind.DMOD, null)).anyLoopbackPorts()
                .outputs(null, null).waits(250, 100, 1).build();
        AtomicInteger answering = new AtomicInteger(1);
        UdpTransport robot = null;
        try (Simulator sim = Simulator.open(config)) {
            InetSocketAddress actions = new InetSocketAddress("127.0.0.1", sim.actionPort());
            UdpTransport[] self = new UdpTransport[1];
            // robot 6 drives slowly north-west, away from everyone
            self[0] = UdpTransport.bind("127.0.0.1", 0, (m, from) -> {
                // as an RCS does, it answers the waiting frames too (the kick-off waits for a second of them)
                if (m instanceof VisionFrame f && f.state() != GameState.ENDED && answering.get() == 1) {
                    self[0].send(new RobotAction(f.tag(), 6, 2.2, 0.5, ActionOp.MOVE, -1), actions);
                }
            });
            robot = self[0];
            robot.send(new VisionSubscription(Channel.RCS, 1, robot.localPort(), 6, true),
                    new InetSocketAddress("127.0.0.1", sim.visionPort()));
            sim.engine().launch();
            MatchEngine engine = sim.engine();
            await().atMost(Duration.ofSeconds(10)).until(() -> engine.snapshot().time().tick() > 10
                    && engine.intake().applied() > 5 && !engine.snapshot().robot(6).failsafe());
            long stopsBefore = engine.intake().failsafeStops();

            answering.set(0);
            await().atMost(Duration.ofSeconds(5)).until(() -> engine.snapshot().robot(6).failsafe());
            RobotView stopped = engine.snapshot().robot(6);
            long at = engine.snapshot().time().tick();
            await().atMost(Duration.ofSeconds(5)).until(() -> engine.snapshot().time().tick() > at + 8);
            RobotView later = engine.snapshot().robot(6);
            assertThat(later.x()).isEqualTo(stopped.x());
            assertThat(later.y()).isEqualTo(stopped.y());
            assertThat(engine.intake().failsafeStops()).isGreaterThan(stopsBefore);

            answering.set(1);
            await().atMost(Duration.ofSeconds(5)).until(() -> !engine.snapshot().robot(6).failsafe()
                    && engine.snapshot().robot(6).x() != stopped.x());
            assertThat(engine.counters().lateOrMissing()).isPositive();
        } finally {
            if (robot != null) {
                robot.close();
            }
        }
    }
}
