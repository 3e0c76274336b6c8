package org.smas.tests.system;

import org.smas.protocol.CoordinationMode;
import org.smas.sim.ClockMode;
import com.fasterxml.jackson.databind.JsonNode;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestInfo;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.extension.ExtendWith;
import org.smas.protocol.ActionOp;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.RobotAction;
import org.smas.protocol.SeenObject;
import org.smas.match.launch.MatchConfig;
import org.smas.match.launch.MatchFailure;
import org.smas.match.launch.MatchResult;

import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.fail;
import static org.awaitility.Awaitility.await;

/** A real simulator, a real coach and five real RCS JVMs on loopback. */
@Tag("system")
@Timeout(value = 4, unit = TimeUnit.MINUTES)
@ExtendWith(KeepLogsOnFailure.class)
class WholeMatchSystemTest {
    private static final List<Integer> WEST = List.of(6, 7, 8, 9, 10);

    @Test
    void fiveRealRobotsAnswerEveryFrameMoveAndKick(TestInfo info) throws Exception {
        Path dir = SystemLogs.fresh(info);
        Path log = dir.resolve("match.log");

        MatchResult r = SystemMatches.play(MatchConfig.lockstep(11, 0.5, dir).withRecord(log));

        SystemMatches.assertCleanLogs(r);
        JsonNode s = r.summary();
        long ticks = s.path("ticks").asLong();
        assertThat(ticks).as("30 simulated seconds at 40 Hz").isEqualTo(1200);
        assertThat(s.path("late_or_missing_actions").asLong()).isZero();
        assertThat(s.path("sim").path("lockstep_timeouts").asLong()).as("lockstep never gave up waiting").isZero();
        assertThat(s.path("coach").path("permits_granted").asLong())
                .as("the coach printed its statistics when stopped (planned passes come from them)").isEqualTo(5);
        assertThat(s.path("actions_applied").asLong()).as("five actions per tick").isEqualTo(5 * ticks);
        // every applied action had its response time measured (and so did the answers to the waiting frames)
        assertThat(s.path("response_ms").path("count").asLong()).isGreaterThanOrEqualTo(5 * ticks);

        MatchLog m = MatchLog.read(log);
        assertThat(m.ticks()).hasSizeGreaterThanOrEqualTo((int) ticks);
        boolean kicked = false;
        for (MatchLog.Tick t : m.ticks().subList(0, (int) ticks)) {
            List<RobotAction> west = t.actions().stream().filter(a -> WEST.contains(a.robotId())).toList();
            assertThat(west).as("tick %d: one action for each west robot", t.frame().tick())
                    .extracting(RobotAction::robotId).containsExactlyInAnyOrderElementsOf(WEST);
            assertThat(west).as("tick %d: actions carry the frame's tag", t.frame().tick())
                    .allSatisfy(a -> assertThat(a.tag()).isEqualTo(t.frame().tag()));
            kicked |= west.stream().anyMatch(a -> a.op() == ActionOp.MOVE_AND_KICK);
        }
        assertThat(kicked).as("some west robot kicked").isTrue();
        for (int id : WEST) {
            assertThat(maxDistanceFromStart(m, id)).as("robot %d moved", id).isGreaterThan(0.1);
        }
        assertThat(maxDistanceFromStart(m, ObjectIds.BALL)).as("the ball moved").isGreaterThan(0.2);
    }

    private static double maxDistanceFromStart(MatchLog m, int id) {
        SeenObject first = m.ticks().get(0).frame().object(id);
        double max = 0;
        for (MatchLog.Tick t : m.ticks()) {
            SeenObject o = t.frame().object(id);
            if (o != null) {
                max = Math.max(max, Math.hypot(o.x() - first.x(), o.y() - first.y()));
            }
        }
        return max;
    }

    @Test
    void aDyingRobotStopsTheMatchAndEveryProcess(TestInfo info) throws Exception {
        Path dir = SystemLogs.fresh(info);
        MatchConfig cfg = MatchConfig.lockstep(5, 1, dir).withClockAndMode(ClockMode.REALTIME, CoordinationMode.SYNCHRONIZED);
        CompletableFuture<MatchResult> match = CompletableFuture.supplyAsync(() -> {
            try {
                return SystemMatches.play(cfg);
            } catch (MatchFailure e) {
                throw new java.util.concurrent.CompletionException(e);
            } catch (Exception e) {
                throw new IllegalStateException(e);
            }
        });
        ProcessHandle victim = await().atMost(Duration.ofSeconds(60)).until(() -> child("--name rcs-2"), Optional::isPresent)
                .orElseThrow();
        // let it get its permit and play a little
        await().atMost(Duration.ofSeconds(60)).until(() -> child("--name rcs-5").isPresent()
                && java.nio.file.Files.size(dir.resolve("rcs-2.log")) > 0);
        victim.destroyForcibly();

        try {
            match.get(90, TimeUnit.SECONDS);
            fail("the match went on without robot 2's process");
        } catch (java.util.concurrent.ExecutionException e) {
            assertThat(e.getCause()).isInstanceOf(MatchFailure.class);
            assertThat(((MatchFailure) e.getCause()).process()).isEqualTo("rcs-2");
        }
        await().atMost(Duration.ofSeconds(30)).until(() -> ProcessHandle.current().children().noneMatch(ProcessHandle::isAlive));
    }

    private static Optional<ProcessHandle> child(String argFragment) {
        return ProcessHandle.current().children()
                .filter(p -> p.info().commandLine().map(c -> c.contains(argFragment)).orElse(false))
                .findFirst();
    }
}
