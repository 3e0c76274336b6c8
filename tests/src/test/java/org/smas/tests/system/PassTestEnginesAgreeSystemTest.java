package org.smas.tests.system;

import com.fasterxml.jackson.databind.node.ObjectNode;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestInfo;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.extension.ExtendWith;
import org.smas.match.MatchEngineKind;
import org.smas.match.passtest.PassScenario;
import org.smas.match.passtest.PassTest;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.stream.IntStream;
import java.util.stream.Stream;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * The ball-passing tests on both engines: a handful of scenarios played as one series by the simulator, coach and
 * five RCS processes over loopback give, scenario by scenario, what the in-process engine gives.
 */
@Tag("system")
@Timeout(value = 2, unit = TimeUnit.MINUTES)
@ExtendWith(KeepLogsOnFailure.class)
class PassTestEnginesAgreeSystemTest {
    private static final long SEED = 2;
    private static final List<String> DESIGN = List.of("--pass-policy", "design");

    @Test
    void processesAndInProcessGiveTheSameOutcomeForEveryScenario(TestInfo info) throws Exception {
        Path dir = SystemLogs.fresh(info);
        // a handful worth comparing: up to three in which the in-process engine saw a pass kicked, then others
        List<PassScenario> all = IntStream.rangeClosed(1, 120).mapToObj(i -> PassScenario.generate(SEED, i)).toList();
        List<ObjectNode> first = PassTest.play(all, MatchEngineKind.INPROC, DESIGN, dir.resolve("survey")).records();
        List<PassScenario> kicked = new ArrayList<>(), quiet = new ArrayList<>();
        for (int i = 0; i < all.size(); i++) {
            (first.get(i).path("kicked").asBoolean() ? kicked : quiet).add(all.get(i));
        }
        List<PassScenario> handful = Stream.concat(kicked.stream().limit(3), quiet.stream().limit(5 - Math.min(3,
                kicked.size()))).sorted((a, b) -> Integer.compare(a.number(), b.number())).toList();

        PassTest.Run processes = PassTest.play(handful, MatchEngineKind.PROCESSES, DESIGN, dir.resolve("processes"));
        PassTest.Run inproc = PassTest.play(handful, MatchEngineKind.INPROC, DESIGN, dir.resolve("inproc"));

        assertThat(processes.records()).hasSize(handful.size());
        for (int i = 0; i < handful.size(); i++) {
            assertThat(processes.records().get(i)).as("scenario %d", handful.get(i).number())
                    .isEqualTo(inproc.records().get(i));
        }
        assertThat(processes.planned()).isEqualTo(inproc.planned());
        try (Stream<Path> logs = Files.list(dir.resolve("processes").resolve("processes"))) {
            SystemMatches.assertCleanLogs(logs.filter(p -> p.toString().endsWith(".log")).toList());
        }
    }
}
