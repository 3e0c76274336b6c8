package org.smas.tests.faults;

import static org.assertj.core.api.Assertions.assertThat;
import static org.awaitility.Awaitility.await;
import static org.smas.tests.faults.FaultTestSupport.INSTALL;
import static org.smas.tests.faults.FaultTestSupport.figure;

import com.fasterxml.jackson.databind.JsonNode;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.time.Instant;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestInfo;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.extension.ExtendWith;
import org.smas.protocol.ObjectIds;
import org.smas.match.launch.ChildProcess;

/**
 * Process faults in a real-time match: robots started before the coach wait for it; a robot killed with
 * SIGKILL stops on the field while the others play on, and its restarted process gets its robot back; a
 * killed coach leaves the robots playing on their last instructions, and its restart gets all five back.
 * The match log then still replays to its last tick.
 */
@Tag("system")
@ExtendWith(FaultTestSupport.class)
class ProcessFaultsSystemTest {

    private static Map<Integer, double[]> positions(FrameWatch w) {
        Map<Integer, double[]> m = new HashMap<>();
        for (int id = ObjectIds.WEST_FIRST; id <= ObjectIds.WEST_FIRST + 4; id++) {
            m.put(id, w.position(id));
        }
        return m;
    }

    private static boolean moved(double[] a, double[] b) {
        return a != null && b != null && (Math.abs(a[0] - b[0]) > 1e-6 || Math.abs(a[1] - b[1]) > 1e-6);
    }

    private static void awaitTicks(FrameWatch w, long ticks) {
        long from = w.tick();
        await().atMost(LiveMatch.WAIT).until(() -> w.tick() >= from + ticks);
    }

    @Test
    @Timeout(300)
    void robotsAndTheCoachDieAndComeBackWhilePlayGoesOn(TestInfo info) throws Exception {
        Path dir = FaultTestSupport.fresh(info);
        try (LiveMatch m = new LiveMatch(INSTALL, dir, "remote", 5, List.of(), List.of(), List.of())) {
            m.startSim();
            // robots first: no coach yet, they wait and retry
            List<ChildProcess> rcs = new ArrayList<>();
            for (int i = 1; i <= 5; i++) {
                rcs.add(m.startRcs(i, "rcs-" + i));
            }
            await().atMost(LiveMatch.WAIT).until(() -> rcs.stream().allMatch(r -> LiveMatch.log(r).contains("not reachable")));
            assertThat(rcs).allMatch(ChildProcess::isAlive);
            ChildProcess coach = m.startCoach("coach");
            await().atMost(LiveMatch.WAIT).until(() -> rcs.stream().allMatch(r -> LiveMatch.robotOf(r).isPresent()));

            try (FrameWatch watch = new FrameWatch(m.ports.vision())) {
                await().atMost(LiveMatch.WAIT).until(() -> watch.running() && watch.tick() > 40);

                // SIGKILL one robot control system
                ChildProcess victim = rcs.get(2);
                int orphan = LiveMatch.robotOf(victim).orElseThrow();
                LiveMatch.killHard(victim);
                assertThat(victim.awaitExit(Duration.ofSeconds(10))).isTrue();
                awaitTicks(watch, 40); // past the failsafe time
                Map<Integer, double[]> before = positions(watch);
                awaitTicks(watch, 40);
                Map<Integer, double[]> after = positions(watch);
                assertThat(moved(before.get(orphan), after.get(orphan))).as("the orphan robot stopped").isFalse();
                long othersMoving = before.keySet().stream().filter(id -> id != orphan)
                        .filter(id -> moved(before.get(id), after.get(id))).count();
                assertThat(othersMoving).as("the other four play on").isGreaterThanOrEqualTo(2);

                // restart it: same robot back, its actions applied again
                Instant restarted = Instant.now();
                ChildProcess back = m.startRcs(3, "rcs-3-restarted");
                String takeover = "robot " + orphan + " is now commanded from";
                await("restarted RCS commands robot " + orphan).atMost(LiveMatch.WAIT)
                        .until(() -> !LiveMatch.stamps(m.sim, takeover).isEmpty() && LiveMatch.robotOf(back).isPresent());
                assertThat(LiveMatch.robotOf(back)).contains(orphan);
                Instant permit = LiveMatch.stamps(back, "permit for robot " + orphan).get(0);
                Instant firstAction = LiveMatch.stamps(m.sim, takeover).get(0);
                Duration permitToAction = Duration.between(permit, firstAction);
                figure("RCS restart: process start -> permit back", Duration.between(restarted, permit).toMillis() + " ms");
                figure("RCS restart: permit back -> first applied action", permitToAction.toMillis() + " ms");
                figure("RCS restart: process start -> first applied action",
                        Duration.between(restarted, firstAction).toMillis() + " ms");
                // about 0.15 s on a quiet machine (the figure above); the bound leaves room for a loaded CI machine
                assertThat(permitToAction).isLessThan(Duration.ofSeconds(3));
                double[] resumed = watch.position(orphan);
                await().atMost(LiveMatch.WAIT).until(() -> moved(resumed, watch.position(orphan)));

                // SIGKILL the coach: robots keep playing on their last instructions
                LiveMatch.killHard(coach);
                assertThat(coach.awaitExit(Duration.ofSeconds(10))).isTrue();
                Map<Integer, double[]> noCoach = positions(watch);
                awaitTicks(watch, 80);
                Map<Integer, double[]> stillPlaying = positions(watch);
                assertThat(noCoach.keySet().stream().filter(id -> moved(noCoach.get(id), stillPlaying.get(id))).count())
                        .as("robots play on without the coach").isGreaterThanOrEqualTo(3);
                Instant coachRestart = Instant.now();
                ChildProcess coach2 = m.startCoach("coach-restarted");
                await().atMost(LiveMatch.WAIT).until(() -> !LiveMatch.stamps(coach2, "5 of 5 held").isEmpty());
                Instant listening = LiveMatch.stamps(coach2, "listening on").get(0);
                Instant allBack = LiveMatch.stamps(coach2, "5 of 5 held").get(0);
                figure("coach restart: process start -> all five reconnected",
                        Duration.between(coachRestart, allBack).toMillis() + " ms");
                figure("coach restart: listening -> all five reconnected",
                        Duration.between(listening, allBack).toMillis() + " ms");
                assertThat(rcs.stream().filter(r -> r != victim)).allMatch(r -> LiveMatch.log(r).contains("coach reconnected"));
                awaitTicks(watch, 20);
            }

            // SIGTERM the simulator: the log and the summary are complete
            m.supervisor.stop(List.of(m.sim));
            JsonNode summary = FaultTestSupport.json(m.simSummary());
            assertThat(summary.path("failsafe_stops").asLong()).as("the orphan's stop is counted").isPositive();
            assertThat(summary.path("late_or_missing_actions").asLong()).isPositive();
            assertThat(summary.path("control").path("refused_not_subscriber").asLong()).isZero();
            Path out = dir.resolve("replay.txt");
            assertThat(FaultTestSupport.replay(m.config.outputs().record(), out)).as(Files.readString(out)).isZero();
            assertThat(Files.readString(out)).contains("replay OK").contains(summary.path("ticks").asText() + " ticks");
        }
    }

    @Test
    @Timeout(120)
    void aKilledSimulatorLeavesALogThatReplaysToWithinOneSecondOfTheEnd(TestInfo info) throws Exception {
        Path dir = FaultTestSupport.fresh(info);
        try (LiveMatch m = new LiveMatch(INSTALL, dir, "baseline", 5, List.of(), List.of(), List.of())) {
            m.startSim();
            long lastSeen;
            try (FrameWatch watch = new FrameWatch(m.ports.vision())) {
                await().atMost(LiveMatch.WAIT).until(() -> watch.running() && watch.tick() > 150);
                LiveMatch.killHard(m.sim);
                assertThat(m.sim.awaitExit(Duration.ofSeconds(10))).isTrue();
                lastSeen = watch.tick();
            }
            Path out = dir.resolve("replay.txt");
            int code = FaultTestSupport.replay(m.config.outputs().record(), out);
            String said = Files.readString(out);
            assertThat(code).as(said).isZero();
            java.util.regex.Matcher at = java.util.regex.Pattern.compile("log ends at tick (\\d+) \\(truncated\\)")
                    .matcher(said);
            assertThat(at.find()).as(said).isTrue();
            long verified = Long.parseLong(at.group(1));
            figure("SIGKILL: ticks missing from the log", (lastSeen - verified) + " (of " + lastSeen + ")");
            // flushed every 40 ticks (one simulated second), so at most one second is missing
            assertThat(verified).isBetween(lastSeen - 41, lastSeen);
        }
    }
}
