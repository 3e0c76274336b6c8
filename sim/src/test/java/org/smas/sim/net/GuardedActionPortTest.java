package org.smas.sim.net;

import static org.assertj.core.api.Assertions.assertThat;
import static org.awaitility.Awaitility.await;

import java.net.DatagramPacket;
import java.net.DatagramSocket;
import java.net.InetSocketAddress;
import java.nio.charset.StandardCharsets;
import java.time.Duration;
import java.util.Map;
import java.util.concurrent.atomic.AtomicLong;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Timeout;
import org.smas.protocol.ActionOp;
import org.smas.protocol.Channel;
import org.smas.protocol.GameState;
import org.smas.protocol.RobotAction;
import org.smas.protocol.VisionFrame;
import org.smas.protocol.VisionSubscription;
import org.smas.sim.ClockMode;
import org.smas.sim.MatchEngine;
import org.smas.sim.NetworkSettings;
import org.smas.sim.SimConfig;
import org.smas.sim.Simulator;
import org.smas.sim.play.TeamKind;
import org.smas.transport.UdpTransport;
import org.smas.transport.fault.FaultSpec;
import org.smas.transport.fault.FaultStats;

/** A real simulator on loopback: strangers' actions and garbage are refused and counted; play goes on. */
class GuardedActionPortTest {

    private static SimConfig realtime() {
        return SimConfig.builder().headless(true)
                .game(new SimConfig.Game(3, 1, 25, ClockMode.REALTIME, TeamKind.REMOTE, TeamKind.DMOD, null)).anyLoopbackPorts()
                .outputs(null, null).waits(250, 100, 1).build();
    }

    /** A robot 6 controller answering every running frame from its own socket. */
    private static UdpTransport robot(Simulator sim, AtomicLong frames) throws Exception {
        InetSocketAddress actions = new InetSocketAddress("127.0.0.1", sim.actionPort());
        UdpTransport[] self = new UdpTransport[1];
        self[0] = UdpTransport.bind("127.0.0.1", 0, (m, from) -> {
            if (m instanceof VisionFrame f) {
                frames.incrementAndGet();
                if (f.state() == GameState.RUNNING) {
                    self[0].send(new RobotAction(f.tag(), 6, 2.2, 0.5, ActionOp.MOVE, -1), actions);
                }
            }
        });
        self[0].send(new VisionSubscription(Channel.RCS, 1, self[0].localPort(), 6, true),
                new InetSocketAddress("127.0.0.1", sim.visionPort()));
        return self[0];
    }

    @Test
    @Timeout(30)
    void strangersAndGarbageAreRefusedCountedAndPlayGoesOn() throws Exception {
        AtomicLong frames = new AtomicLong();
        try (Simulator sim = Simulator.open(realtime());
             UdpTransport robot = robot(sim, frames);
             UdpTransport stranger = UdpTransport.bind("127.0.0.1", 0, null);
             DatagramSocket raw = new DatagramSocket()) {
            MatchEngine engine = sim.engine();
            engine.launch();
            await().atMost(Duration.ofSeconds(10)).until(() -> engine.intake().appliedBy(6) > 10);
            InetSocketAddress actions = new InetSocketAddress("127.0.0.1", sim.actionPort());
            InetSocketAddress vision = new InetSocketAddress("127.0.0.1", sim.visionPort());

            // well-formed actions for the live robot from another socket on the same host
            for (int i = 0; i < 50; i++) {
                stranger.send(new RobotAction(engine.snapshot().time().tick(), 6, 0, 1, ActionOp.MOVE_AND_KICK, -1), actions);
            }
            byte[][] garbage = {"CH 7;TAG x;ID 6 0 1 10;".getBytes(StandardCharsets.US_ASCII), {(byte) 0xff, 0, 1},
                    "CH 9;TAG 1;".getBytes(StandardCharsets.US_ASCII), "x".repeat(5000).getBytes(StandardCharsets.US_ASCII)};
            for (int i = 0; i < 40; i++) {
                for (byte[] g : garbage) {
                    raw.send(new DatagramPacket(g, g.length, actions));
                    raw.send(new DatagramPacket(g, g.length, vision));
                }
            }
            await().atMost(Duration.ofSeconds(10)).until(() -> engine.intake().dropped(DropReason.NOT_PERMITTED) >= 50
                    && sim.actionTraffic().inboundDropped() >= 160);
            long applied = engine.intake().appliedBy(6);
            long tick = engine.snapshot().time().tick();
            await().atMost(Duration.ofSeconds(10)).until(() -> engine.intake().appliedBy(6) > applied + 10
                    && engine.snapshot().time().tick() > tick + 10);

            assertThat(engine.intake().guard().refusedHeldByOther()).isGreaterThanOrEqualTo(50);
            Map<String, Object> rejected = sim.rejectedInput();
            @SuppressWarnings("unchecked")
            Map<String, Object> actionPort = (Map<String, Object>) rejected.get("action_port");
            assertThat((Long) actionPort.get("malformed")).isGreaterThanOrEqualTo(40);
            assertThat((Long) actionPort.get("non_ascii")).isGreaterThanOrEqualTo(40);
            assertThat((Long) actionPort.get("unknown_channel")).isGreaterThanOrEqualTo(40);
            assertThat((Long) actionPort.get("oversized")).isGreaterThanOrEqualTo(40);
            await().atMost(Duration.ofSeconds(5)).until(() -> sim.rejectedInput().get("vision_port") instanceof Map<?, ?> v
                    && ((Long) v.get("malformed")) + ((Long) v.get("oversized")) + ((Long) v.get("non_ascii"))
                    + ((Long) v.get("unknown_channel")) >= 160);
        }
    }

    @Test
    @Timeout(30)
    void injectedLossReachesTheRobotAndTheCounters() throws Exception {
        AtomicLong frames = new AtomicLong();
        NetworkSettings lossy = new NetworkSettings(FaultSpec.parse("loss=0.5,delay=2ms,jitter=1ms"), 9,
                NetworkSettings.DEFAULT_CONTROL_HOLD_MS);
        try (Simulator sim = Simulator.open(realtime(), lossy); UdpTransport robot = robot(sim, frames)) {
            MatchEngine engine = sim.engine();
            engine.launch();
            await().atMost(Duration.ofSeconds(15)).until(() -> engine.intake().appliedBy(6) > 40);
            FaultStats visionFaults = sim.faults().visionFrames();
            FaultStats actionFaults = sim.faults().actions();
            long offered = visionFaults.offered();
            long lost = visionFaults.lost();
            assertThat(lost).isBetween(offered / 4, offered * 3 / 4);
            assertThat(actionFaults.lost()).isPositive();
            assertThat(frames.get()).isLessThan(offered - lost / 2);
            assertThat(engine.intake().appliedBy(6)).isLessThan(actionFaults.offered());
        }
    }
}
