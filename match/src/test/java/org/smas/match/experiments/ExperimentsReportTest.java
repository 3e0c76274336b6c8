package org.smas.match.experiments;

import com.fasterxml.jackson.databind.node.ObjectNode;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.smas.match.summary.JsonFiles;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;

import static org.assertj.core.api.Assertions.assertThat;

class ExperimentsReportTest {

    private static ObjectNode match(long seed, int west, int east, int kicked, int completed) throws Exception {
        return (ObjectNode) JsonFiles.MAPPER.readTree(String.format(
                "{\"seed\":%d,\"score\":{\"west\":%d,\"east\":%d},\"speed_x\":25.0,"
                        + "\"passes\":{\"planned\":%d,\"kicked\":%d,\"completed\":%d,\"completed_teammate\":0,"
                        + "\"intercepted\":%d,\"lost\":0},"
                        + "\"response_ms\":{\"p50\":0.3,\"p90\":0.5,\"p99\":1.2,\"max\":4,\"count\":100}}",
                seed, west, east, kicked + 1, kicked, completed, kicked - completed));
    }

    @Test
    void teamRecordCountsWinsDrawsLossesAndGoals() throws Exception {
        TeamRecord r = TeamRecord.of("x", List.of(match(1, 3, 1, 0, 0), match(2, 1, 1, 0, 0), match(3, 0, 2, 0, 0)));
        assertThat(r).isEqualTo(new TeamRecord("x", 3, 1, 1, 1, 4, 4));
        assertThat(r.goalRatio()).isEqualTo(1.0);
        assertThat(TeamRecord.of("y", List.of(match(1, 2, 0, 0, 0))).goalRatio()).isInfinite();
    }

    @Test
    void passTotalsSumMatchesAndSuccessIsCompletedOverKicked() throws Exception {
        PassTotals t = PassTotals.of(List.of(match(1, 0, 0, 10, 9), match(2, 0, 0, 10, 8)));
        assertThat(t.kicked()).isEqualTo(20);
        assertThat(t.completed()).isEqualTo(17);
        assertThat(t.planned()).isEqualTo(22);
        assertThat(t.successPct()).isEqualTo(85.0);
        assertThat(PassTotals.of(List.of()).successPct()).isNaN();
    }

    @Test
    void reportHasMachineAndEverySectionAndPlotsArePngs(@TempDir Path dir) throws Exception {
        ExperimentData d = new ExperimentData();
        d.minutes = 5;
        d.realtimeMinutes = 1;
        d.realtimeByMode.put("synchronized", match(1, 0, 0, 0, 0));
        d.realtimeByMode.put("sequential", match(1, 0, 0, 0, 0));
        d.coached.add(match(1, 3, 1, 10, 9));
        d.baseline.add(match(1, 1, 1, 0, 0));
        d.failures.add("remote lockstep seed 2: rcs-3 exited with code 1");
        MachineInfo m = new MachineInfo(2, "Some CPU", "8.0 GiB", "Linux", "OpenJDK 17", "abc123", "0.5 / 0.4 / 0.3");

        String md = ResultsReport.markdown(m, d);

        assertThat(md).contains("2 cores, Some CPU, 8.0 GiB", "OpenJDK 17", "`abc123`", "0.5 / 0.4 / 0.3",
                "## 1. Response time", "## 2. Pass success", "## 3. Against the DMod-style team",
                "| 11 | 10 | 9 | 0 | 1 | 0 | 90.0 % |", "seed 2: rcs-3 exited");

        Plots.latency(Map.of("synchronized", d.realtimeByMode.get("synchronized")), dir.resolve("l.png"));
        Plots.passOutcomes(PassTotals.of(d.coached), dir.resolve("p.png"));
        Plots.goals(Map.of("coached", d.coached, "DMod vs coached", d.coached), dir.resolve("g.png"));
        for (String f : List.of("l.png", "p.png", "g.png")) {
            byte[] head = Files.readAllBytes(dir.resolve(f));
            assertThat(head).startsWith((byte) 0x89, (byte) 'P', (byte) 'N', (byte) 'G');
        }
    }

    @Test
    void everyTargetIsJudgedFromTheFigures() throws Exception {
        ExperimentData d = new ExperimentData();
        d.realtimeByMode.put("synchronized", match(1, 0, 0, 0, 0));
        d.realtimeByMode.put("sequential", (ObjectNode) JsonFiles.MAPPER.readTree(
                "{\"response_ms\":{\"p50\":0.7,\"p99\":1.9,\"count\":10}}"));
        for (long seed = 1; seed <= 3; seed++) {
            d.coached.add(match(seed, 3, 2, 10, 8));
            d.baseline.add(match(seed, 1, 1, 0, 0));
        }
        d.speed.add(match(1, 0, 0, 0, 0));
        MachineInfo m = new MachineInfo(2, "cpu", "1 GiB", "Linux", "JDK", "abc", "0 / 0 / 0");

        String md = ResultsReport.markdown(m, d);

        // response 0.3 / 1.2 ms meets both limits; 0.7 ms misses p50 while 1.9 ms meets p99
        assertThat(md).contains("- synchronized: p50 0.300 ms — **met**; p99 1.200 ms — **met**.",
                "- sequential: p50 0.700 ms — **missed**; p99 1.900 ms — **met**.",
                // 24 of 30 passes: 80 % < 90 %
                "Success 80.0 %: target ≥ 90 % — **missed**.",
                // 9 goals for 6 against: 1.5 ≥ 1.25; three wins of three; +1 every seed: the CI is [+1, +1]
                "- goals for ÷ against 1.50 — target ≥ 1.25× — **met**",
                "- wins 100 % — target ≥ 70 % of matches — **met**",
                "low end +1.00 — target > 0 goals — **met**",
                "Mean 25.0× real time (target ≥ 20× real time — **met**).");
    }

    @Test
    void machineProbeReadsThisMachine(@TempDir Path notARepo) {
        MachineInfo m = MachineInfo.probe(notARepo);
        assertThat(m.cores()).isEqualTo(Runtime.getRuntime().availableProcessors());
        assertThat(m.jdk()).contains(System.getProperty("java.version"));
        assertThat(m.commit()).isEqualTo("unknown");
    }
}
