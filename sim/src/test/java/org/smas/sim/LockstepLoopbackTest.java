package org.smas.sim;

import static org.assertj.core.api.Assertions.assertThat;
import static org.awaitility.Awaitility.await;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.net.InetSocketAddress;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicLong;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.smas.protocol.ActionOp;
import org.smas.protocol.Channel;
import org.smas.protocol.GameState;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.ProtocolCodec;
import org.smas.protocol.RobotAction;
import org.smas.protocol.SeenObject;
import org.smas.protocol.VisionFrame;
import org.smas.protocol.VisionSubscription;
import org.smas.sim.play.TeamKind;
import org.smas.sim.record.MatchLogReader;
import org.smas.sim.replay.ReplayReport;
import org.smas.sim.replay.ReplayVerifier;
import org.smas.sim.team.TeamRoster;
import org.smas.transport.UdpTransport;

/** Five fake remote robots over loopback UDP against the lockstep clock; the recorded match replays. */
class LockstepLoopbackTest {

    @Test
    void lockstepWaitsForEveryRemoteRobotAndTheLogReplays(@TempDir Path dir) throws Exception {
        Path log = dir.resolve("match.log");
        Path summary = dir.resolve("summary.json");
        SimConfig config = SimConfig.builder().headless(true)
                .game(new SimConfig.Game(11, 0.05, 25, ClockMode.LOCKSTEP, TeamKind.REMOTE, TeamKind.DMOD, null)).anyLoopbackPorts()
                .outputs(log, summary).waits(5_000, 5_000, -1).build();
        List<UdpTransport> robots = new ArrayList<>();
        AtomicLong sentMicros = new AtomicLong(-1);
        AtomicLong lastTick = new AtomicLong(-1);
        AtomicBoolean lockstepFlag = new AtomicBoolean();
        try (Simulator sim = Simulator.open(config)) {
            InetSocketAddress vision = new InetSocketAddress("127.0.0.1", sim.visionPort());
            InetSocketAddress actions = new InetSocketAddress("127.0.0.1", sim.actionPort());
            for (int id = ObjectIds.WEST_FIRST; id <= ObjectIds.WEST_LAST; id++) {
                int robot = id;
                UdpTransport[] self = new UdpTransport[1];
                self[0] = UdpTransport.bind("127.0.0.1", 0, (m, from) -> {
                    if (m instanceof VisionFrame f && robot == ObjectIds.WEST_FIRST) {
                        sentMicros.accumulateAndGet(f.sentMicros(), Math::max);
                        lastTick.accumulateAndGet(f.tick(), Math::max);
                        lockstepFlag.set(f.lockstep());
                    }
                    if (m instanceof VisionFrame f && f.state() == GameState.RUNNING) {
                        SeenObject me = f.object(robot);
                        SeenObject ball = f.object(ObjectIds.BALL);
                        double steer = Math.atan2(ball.y() - me.y(), ball.x() - me.x());
                        self[0].send(new RobotAction(f.tag(), robot, steer, 0.6, ActionOp.MOVE, 50), actions);
                    }
                });
                robots.add(self[0]);
                self[0].send(new VisionSubscription(Channel.RCS, 1, self[0].localPort(), robot, true), vision);
            }
            Thread match = new Thread(sim::runToEnd);
            match.start();
            await().atMost(Duration.ofSeconds(20)).until(() -> sim.engine().isEnded());
            match.join(5_000);
            MatchEngine e = sim.engine();
            assertThat(e.match().tick()).isEqualTo(120);
            assertThat(e.counters().lockstepTimeouts()).isZero();
            assertThat(e.counters().lateOrMissing()).isZero();
            assertThat(e.intake().applied()).isGreaterThanOrEqualTo(5 * 120);
            assertThat(e.intake().droppedTotal()).isZero();
            assertThat(e.latency().count()).isGreaterThanOrEqualTo(5 * 120);
            // frames carry the tick, the send time and the clock in their TK piece
            await().atMost(Duration.ofSeconds(5)).until(() -> lastTick.get() == 120);
            assertThat(sentMicros.get()).isGreaterThan(1_600_000_000_000_000L);
            assertThat(lockstepFlag.get()).isTrue();
            // the remote robots did move
            assertThat(e.snapshot().robot(8).x()).isNotEqualTo(-0.15);
        } finally {
            robots.forEach(UdpTransport::close);
        }
        JsonNode json = new ObjectMapper().readTree(Files.readString(summary));
        assertThat(json.get("ticks").asLong()).isEqualTo(120);
        assertThat(json.get("actions_applied").asLong()).isGreaterThanOrEqualTo(600);
        assertThat(json.get("response_ms").get("count").asLong()).isGreaterThanOrEqualTo(600);
        assertThat(json.get("decision_ms").get("p50").asDouble()).isBetween(0.04, 0.06);
        assertThat(json.has("network_ms")).isTrue();
        assertThat(json.get("score").has("west")).isTrue();

        try (MatchLogReader reader = MatchLogReader.open(log)) {
            ReplayReport report = new ReplayVerifier(new ProtocolCodec(), TeamRoster::of).verify(reader, null);
            assertThat(report.matches()).as(report.describe()).isTrue();
            assertThat(report.truncated()).isFalse();
            assertThat(report.ticksVerified()).isEqualTo(120);
        }
    }
}
