package org.smas.match.passtest;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.IntStream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.smas.match.MatchEngineKind;
import org.smas.match.summary.JsonFiles;
import picocli.CommandLine;

class PassTestTest {
    private static final List<String> DESIGN = List.of("--pass-policy", "design");

    @TempDir
    Path dir;

    @Test
    void aScenarioPlaysTheSameAloneAsAfterOthers() throws Exception {
        List<PassScenario> series = IntStream.rangeClosed(1, 200).mapToObj(i -> PassScenario.generate(2, i)).toList();
        List<ObjectNode> inSeries = PassTest.play(series, MatchEngineKind.INPROC, DESIGN, dir.resolve("all")).records();
        assertThat(inSeries).hasSize(200);
        // the first, and up to three that kicked
        List<Integer> picked = new ArrayList<>(List.of(0));
        for (int i = 1; i < inSeries.size() && picked.size() < 4; i++) {
            if (inSeries.get(i).path("kicked").asBoolean()) {
                picked.add(i);
            }
        }
        for (int i : picked) {
            ObjectNode alone = PassTest.play(List.of(series.get(i)), MatchEngineKind.INPROC, DESIGN,
                    dir.resolve("alone-" + i)).records().get(0);
            assertThat(alone).as("scenario %d", i + 1).isEqualTo(inSeries.get(i));
        }
    }

    @Test
    void theirGoalieKeepsItsGoalActiveAndTheRestArePlaced() {
        PassScenario sc = PassScenario.generate(1, 3);
        var s = PassArrangement.of(sc);
        assertThat(s.frozen()).doesNotContain(PassArrangement.CARRIER, PassArrangement.RECEIVER,
                PassArrangement.THEIR_GOALIE);
        assertThat(s.robots()).anySatisfy(p -> {
            assertThat(p.id()).isEqualTo(PassArrangement.THEIR_GOALIE);
            assertThat(p.x()).isGreaterThan(1.1);
        });
        assertThat(s.robots()).extracting(p -> p.id()).doesNotHaveDuplicates().hasSize(10);
        // the opponents in play and their goalie are the only east robots not frozen
        assertThat(IntStream.rangeClosed(11, 15).filter(id -> !s.frozen().contains(id)).count())
                .isEqualTo(sc.opponents().size() + 1);
        assertThat(sc.laneDistance()).isLessThanOrEqualTo(PassScenario.segmentDistance(PassScenario.GOALIE_X,
                PassScenario.GOALIE_Y, sc.ballX(), sc.ballY(), sc.receiverX(), sc.receiverY()));
    }

    @Test
    void theReportCountsEveryScenarioAndSaysWhyPassesFailed() throws Exception {
        Path out = dir.resolve("out");
        int rc = run("--scenarios", "6", "--seed", "2", "--out", out.toString());
        assertThat(rc).isZero();
        ObjectNode r = JsonFiles.readObject(out.resolve("passtest.json"));
        assertThat(r.path("scenarios").asInt()).isEqualTo(6);
        assertThat(r.path("records")).hasSize(6);
        long kicked = r.path("kicked").asLong();
        long completed = r.path("completed").asLong();
        assertThat(r.has("success_pct")).isTrue();
        long failures = 0;
        for (var it = r.path("failures").fields(); it.hasNext(); ) {
            var e = it.next();
            failures += e.getValue().isNumber() ? e.getValue().asLong() : 0;
        }
        assertThat(completed + failures).isEqualTo(6);
        assertThat(kicked).isLessThanOrEqualTo(6);
        int banded = 0;
        for (var b : r.path("by_length")) {
            banded += b.path("scenarios").asInt();
        }
        assertThat(banded).isEqualTo(6);
        banded = 0;
        for (var b : r.path("by_lane_distance")) {
            banded += b.path("scenarios").asInt();
        }
        assertThat(banded).isEqualTo(6);
    }

    @Test
    void badCommandLinesExitWith2() {
        assertThat(run("--scenarios", "0")).isEqualTo(2);
        assertThat(run("--engine", "threads")).isEqualTo(2);
        assertThat(run("--scenarios", "1", "--pass-policy", "psychic")).isEqualTo(2);
        assertThat(new CommandLine(new PassTestMain()).getUsageMessage()).contains("--engine", "inproc|processes",
                "--scenarios", "--seed", "--out", "--pass-policy");
    }

    private static int run(String... args) {
        PrintStream out = System.out, err = System.err;
        try {
            System.setOut(new PrintStream(new ByteArrayOutputStream(), true, StandardCharsets.UTF_8));
            System.setErr(new PrintStream(new ByteArrayOutputStream(), true, StandardCharsets.UTF_8));
            return new CommandLine(new PassTestMain()).execute(args);
        } finally {
            System.setOut(out);
            System.setErr(err);
        }
    }
}
