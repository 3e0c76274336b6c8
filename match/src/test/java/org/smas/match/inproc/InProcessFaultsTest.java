package org.smas.match.inproc;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.atomic.AtomicReference;
import java.util.function.UnaryOperator;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.smas.match.MatchEngineKind;
import org.smas.match.MatchMain;
import org.smas.match.launch.MatchConfig;
import org.smas.match.launch.MatchResult;
import org.smas.match.tournament.Progress;
import org.smas.match.tournament.TournamentMain;
import org.smas.protocol.GameState;
import org.smas.protocol.ObjectIds;
import org.smas.sim.MatchEngine;
import org.smas.sim.play.RobotCommand;
import org.smas.sim.play.Roster;
import picocli.CommandLine;

/** Injected loss and duplication on the in-process engine: the same streams, seeds and meaning as the processes. */
class InProcessFaultsTest {
    private static final double MINUTES = 0.25;

    @TempDir
    Path tmp;

    private MatchResult play(String name, String faults, long faultsSeed, double minutes) throws Exception {
        MatchConfig c = MatchConfig.lockstep(3, minutes, tmp.resolve(name)).withRecord(tmp.resolve(name + ".log"));
        return InProcessMatch.play(faults == null ? c : c.withFaults(faults, faultsSeed));
    }

    private byte[] log(String name) throws Exception {
        return Files.readAllBytes(tmp.resolve(name + ".log"));
    }

    @Test
    void theSameSeedsGiveTheSameLogUnderFaults() throws Exception {
        play("clean", null, 0, MINUTES);
        play("a", "loss=0.1,dup=0.05", 7, MINUTES);
        play("b", "loss=0.1,dup=0.05", 7, MINUTES);
        play("other-seed", "loss=0.1,dup=0.05", 8, MINUTES);

        assertThat(log("a")).hasSizeGreaterThan(1000).isEqualTo(log("b"));
        assertThat(log("a")).as("the faults change the match").isNotEqualTo(log("clean"));
        assertThat(log("other-seed")).as("another faults seed, other fates").isNotEqualTo(log("a"));
    }

    @ParameterizedTest
    @ValueSource(strings = {"loss=0", "loss=0,dup=0", "none"})
    void noLossPlaysTheMatchWithoutFaults(String faults) throws Exception {
        play("clean", null, 0, MINUTES);
        MatchResult r = play("zero", faults, 7, MINUTES);

        assertThat(log("zero")).isEqualTo(log("clean"));
        JsonNode f = r.summary().path("sim").path("faults");
        assertThat(f.path("vision_frames").path("offered").asLong()).as("no fault layer, as in the processes").isZero();
        assertThat(r.summary().path("late_or_missing_actions").asLong()).isZero();
    }

    @Test
    void theCountedLossIsNearTheRequestedRateOnEveryStream() throws Exception {
        MatchResult r = play("lossy", "loss=0.1", 5, 1);
        JsonNode s = r.summary();
        JsonNode f = s.path("sim").path("faults");

        assertThat(f.path("spec").asText()).startsWith("loss=0.1,");
        assertThat(f.path("seed").asLong()).isEqualTo(5);
        assertThat(f.path("vision_frames").path("offered").asLong()).as("each frame to the coach and five robots")
                .isEqualTo(6 * s.path("frames_sent").asLong());
        assertThat(f.path("instructions").path("offered").asLong()).as("each instruction the coach sent")
                .isEqualTo(s.path("coach").path("instructions_sent").asLong());
        for (String stream : List.of("vision_frames", "actions", "instructions")) {
            JsonNode n = f.path(stream);
            double rate = (double) n.path("lost").asLong() / n.path("offered").asLong();
            assertThat(n.path("offered").asLong()).as(stream).isGreaterThan(5_000);
            assertThat(rate).as(stream + " loss rate").isBetween(0.085, 0.115);
            assertThat(n.path("duplicated").asLong()).as(stream).isZero();
        }
        assertThat(s.path("late_or_missing_actions").asLong()).isPositive();
        assertThat(s.path("sim").path("lockstep_timeouts").asLong()).as("a tick that misses an answer times out")
                .isPositive();
    }

    @Test
    void aRobotActsOnceOnEachFrameThatReachesItAndNeverOnALostOne() throws Exception {
        MatchResult r = play("lossy", "loss=0.2", 2, 1);
        JsonNode f = r.summary().path("sim").path("faults");
        long framesDelivered = f.path("vision_frames").path("offered").asLong()
                - f.path("vision_frames").path("lost").asLong();
        // a sixth of the delivered datagrams went to the coach (up to the binomial spread of its losses)
        double toRobots = framesDelivered * 5.0 / 6;
        long actionsSent = f.path("actions").path("offered").asLong();

        assertThat((double) actionsSent).isCloseTo(toRobots, org.assertj.core.data.Percentage.withPercentage(1));
    }

    @Test
    void aTickWithoutANewActionKeepsTheRobotsPreviousCommand() throws Exception {
        MatchConfig config = MatchConfig.lockstep(4, MINUTES, tmp.resolve("keep")).withFaults("loss=0.2", 3);
        AtomicReference<Roster> roster = new AtomicReference<>();
        UnaryOperator<Roster> keep = r -> {
            roster.set(r);
            return r;
        };
        InProcessMatch.Session session = InProcessMatch.Session.open(config, keep);
        MatchEngine engine = session.engine();
        int robot = ObjectIds.WEST_FIRST + 2;
        // per tick played: the command it applied, and the robot's actions accepted up to the next tick
        List<RobotCommand> applied = new ArrayList<>();
        List<Long> accepted = new ArrayList<>();
        engine.addListener(snapshot -> {
            if (snapshot.time().state() == GameState.RUNNING && snapshot.time().tick() > 0) {
                applied.add(roster.get().relayed(robot).current());
                accepted.add(engine.intake().acceptedFrom(robot));
            }
        });
        session.run();

        int kept = 0;
        for (int k = 1; k + 1 < applied.size(); k++) {
            if (accepted.get(k).equals(accepted.get(k - 1))) {
                // no action came in tick k (its frame or its action was lost): tick k+1 plays the same command
                assertThat(applied.get(k + 1)).as("tick %d", k + 1).isEqualTo(applied.get(k));
                kept++;
            }
        }
        assertThat(kept).as("ticks without a new action").isGreaterThan(applied.size() / 20);
        assertThat(session.result().summary().path("sim").path("faults").path("actions").path("lost").asLong())
                .isPositive();
    }

    @ParameterizedTest
    @ValueSource(strings = {"delay=5ms", "jitter=1ms", "reorder=0.01", "loss=0.1,delay=1ms"})
    void faultsThatNeedTimeAreRefusedBeforeAnythingStarts(String faults) {
        MatchConfig c = MatchConfig.lockstep(1, MINUTES, tmp.resolve("x")).withFaults(faults, 1);
        assertThatThrownBy(() -> InProcessMatch.check(c)).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("loss and dup only").hasMessageContaining("--engine processes")
                .hasMessageNotContaining("\n");
        assertThat(Files.exists(tmp.resolve("x"))).isFalse();
        assertThat(new CommandLine(new MatchMain()).execute("--engine", "inproc", "--clock", "lockstep",
                "--minutes", "0.1", "--faults", faults)).isEqualTo(2);
    }

    @ParameterizedTest
    @ValueSource(strings = {"loss=1.5", "loss=abc", "bogus=1", "delay=5"})
    void badSpecsAreRefusedByTheCommandLines(String faults) {
        assertThat(new CommandLine(new MatchMain()).execute("--engine", "inproc", "--clock", "lockstep",
                "--minutes", "0.1", "--faults", faults)).isEqualTo(2);
        assertThat(tournament("--faults", faults, "--out", tmp.resolve("t").toString())).isEqualTo(2);
        assertThat(Files.exists(tmp.resolve("t"))).isFalse();
    }

    @Test
    void aTournamentPlaysUnderLossInProcess() throws Exception {
        Path out = tmp.resolve("tour");
        assertThat(tournament("--faults", "loss=0.1", "--out", out.toString())).isZero();

        JsonNode match = org.smas.match.summary.JsonFiles.readObject(out.resolve("matches").resolve("coached-1.json"));
        assertThat(match.path("sim").path("faults").path("actions").path("lost").asLong()).isPositive();
    }

    private int tournament(String... more) {
        PrintStream quiet = new PrintStream(new ByteArrayOutputStream(), true, StandardCharsets.UTF_8);
        List<String> args = new ArrayList<>(List.of("--engine", "inproc", "--seeds", "1-2", "--minutes", "0.1",
                "--jobs", "1"));
        args.addAll(List.of(more));
        return TournamentMain.commandLine(MatchEngineKind::runner, quiet, quiet, new Progress(quiet, false,
                System::nanoTime)).execute(args.toArray(String[]::new));
    }
}
