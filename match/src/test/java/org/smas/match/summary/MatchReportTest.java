package org.smas.match.summary;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.smas.match.launch.MatchConfig;
import org.smas.match.launch.SideSetup;
import org.smas.protocol.CoordinationMode;
import org.smas.protocol.Side;
import org.smas.report.CoachReport;
import org.smas.report.Latency;
import org.smas.report.PassCounts;
import org.smas.report.PassRecord;
import org.smas.report.ReportJson;
import org.smas.report.Score;
import org.smas.report.SimReport;

class MatchReportTest {
    private static final MatchConfig CFG = MatchConfig.lockstep(7, 0.5, Path.of("target/x"));
    private static final PassCounts NO_PASSES = new PassCounts(0, 0, 0, 0, 0, 0);

    @Test
    void mergesSimulatorGroundTruthWithTheCoachsPlannedPasses() {
        Latency response = new Latency(0.2, 0.4, 0.9, 3.0, 0.3, 6000, List.of(List.of(0.0, 0.1), List.of(100.0, 3.0)));
        SimReport sim = TestReports.sim(new Score(2, 1), 1200, new PassCounts(8, 6, 1, 1, 0, 0), Map.of(), response,
                1.5);

        ObjectNode s = MatchReport.of(CFG, sim, TestReports.coach(3, 11), 1.5).toJson();

        assertThat(s.path("seed").asLong()).isEqualTo(7);
        assertThat(s.path("clock").asText()).isEqualTo("lockstep");
        assertThat(s.path("score").path("west").asInt()).isEqualTo(2);
        assertThat(s.path("score").path("east").asInt()).isEqualTo(1);
        assertThat(s.path("passes").path("planned").asLong()).isEqualTo(11);
        assertThat(s.path("passes").path("kicked").asLong()).isEqualTo(8);
        assertThat(s.path("passes").path("success_pct").asDouble()).isEqualTo(75.0); // 6 of 8
        assertThat(s.path("response_ms").path("p99").asDouble()).isEqualTo(0.9);
        assertThat(s.path("response_ms").path("distribution").size()).isEqualTo(2);
        assertThat(s.path("response_ms").has("mean")).isFalse();
        // 1200 ticks × 25 ms = 30 s simulated in 1.5 s of the simulator's run
        assertThat(s.path("speed_x").asDouble()).isEqualTo(20.0);
        assertThat(s.path("coach").path("goalie_swaps").asInt()).isEqualTo(3);
        assertThat(s.path("sim").path("ticks_per_second").asInt()).isEqualTo(800);
        assertThat(s.path("sim").path("tick_ms").asInt()).isEqualTo(25);
    }

    /** West (6-10): two completed, one intercepted, one short; east (11-15): one completed, one out of play. */
    private static final List<PassRecord> BOTH_SIDES_PASSES = List.of(pass(7, 8, false, "completed"),
            pass(8, 9, false, "completed"), pass(12, 13, false, "completed"), pass(9, 10, false, "intercepted"),
            pass(13, 14, false, "out_of_play"), pass(6, 7, true, "completed"));

    @Test
    void eachSideHasItsOwnPassesWhenTwoCoachedTeamsMeet() {
        // robot 14 of the east kicked the pass still open at the final whistle
        SimReport sim = TestReports.sim(new Score(1, 1), 1200, new PassCounts(5, 3, 0, 1, 1, 0, 1, 1, 14),
                BOTH_SIDES_PASSES, Map.of(), TestReports.NONE, 1.5);
        MatchConfig twoCoached = CFG.with(b -> b.east(SideSetup.parse("coached", CoordinationMode.SYNCHRONIZED)));

        ObjectNode s = MatchReport.ofCoaches(twoCoached, sim,
                Map.of(Side.WEST, TestReports.coach(0, 9), Side.EAST, TestReports.coach(2, 4)), 1.5).toJson();

        // "passes" keeps counting the match's passes: both teams' here, the coached team's with one coach; its
        // planned count and the summary's coach are the west coach's
        assertThat(s.path("passes").path("kicked").asLong()).isEqualTo(5);
        assertThat(s.path("passes").path("planned").asLong()).isEqualTo(9);
        assertThat(s.path("passes").path("open_at_end").asLong()).isEqualTo(1);
        assertThat(s.path("coach").path("goalie_swaps").asLong()).isZero();
        ObjectNode west = (ObjectNode) s.path("passes_by_side").path("west");
        assertThat(west.path("planned").asLong()).isEqualTo(9);
        assertThat(west.path("kicked").asLong()).isEqualTo(3);
        assertThat(west.path("completed").asLong()).isEqualTo(2);
        assertThat(west.path("intercepted").asLong()).isEqualTo(1);
        assertThat(west.path("short").asLong()).isEqualTo(1);
        assertThat(west.path("open_at_end").asLong()).isZero();
        assertThat(west.path("success_pct").asDouble()).isEqualTo(66.67);
        ObjectNode east = (ObjectNode) s.path("passes_by_side").path("east");
        assertThat(east.path("planned").asLong()).as("the east coach's own report").isEqualTo(4);
        assertThat(east.path("kicked").asLong()).isEqualTo(2);
        assertThat(east.path("completed").asLong()).isEqualTo(1);
        assertThat(east.path("lost").asLong()).isEqualTo(1);
        assertThat(east.path("short").asLong()).isZero();
        assertThat(east.path("open_at_end").asLong()).isEqualTo(1);
        // both sides have the match's keys, in its order
        assertThat(keys(west)).isEqualTo(keys(s.path("passes"))).isEqualTo(keys(east));
        // and each its own coach's report: the east coach swapped its goalie twice
        assertThat(keys(s.path("coach_by_side"))).containsExactly("west", "east");
        assertThat(s.path("coach_by_side").path("west")).isEqualTo(s.path("coach"));
        assertThat(s.path("coach_by_side").path("east").path("goalie_swaps").asLong()).isEqualTo(2);
        assertThat(s.path("coach_by_side").path("east").path("passes_planned").asLong()).isEqualTo(4);
    }

    @Test
    void aSideWithoutACoachPlannedNothingAndOnlyTheSimulatorsOpenPassCounts() {
        // a report written before the open pass's passer was known (0): no side has it
        SimReport sim = TestReports.sim(new Score(0, 0), 1200, new PassCounts(5, 3, 0, 1, 1, 0, 1, 1, 0),
                BOTH_SIDES_PASSES, Map.of(), TestReports.NONE, 1.5);

        ObjectNode s = MatchReport.of(CFG, sim, TestReports.coach(0, 9), 1.5).toJson();

        assertThat(s.path("passes_by_side").path("west").path("planned").asLong()).isEqualTo(9);
        assertThat(s.path("passes_by_side").path("east").path("planned").asLong()).as("dmod has no coach").isZero();
        assertThat(s.path("passes").path("open_at_end").asLong()).isEqualTo(1);
        assertThat(s.path("passes_by_side").path("west").path("open_at_end").asLong()).isZero();
        assertThat(s.path("passes_by_side").path("east").path("open_at_end").asLong()).isZero();
        assertThat(keys(s.path("coach_by_side"))).as("one coach, west's").containsExactly("west");
    }

    private static List<String> keys(JsonNode n) {
        List<String> keys = new ArrayList<>();
        n.fieldNames().forEachRemaining(keys::add);
        return keys;
    }

    private static PassRecord pass(int passer, int receiver, boolean tooShort, String outcome) {
        return new PassRecord(null, 10, 20, passer, receiver, 0.5, tooShort ? 0.1 : 0.5, tooShort, outcome,
                outcome.startsWith("completed") ? receiver : 0);
    }

    @Test
    void noCoachAndNoPassKickedHaveNoSuccessRate() {
        ObjectNode s = MatchReport.of(CFG, TestReports.sim(new Score(0, 0), 10, NO_PASSES, 1.0), null, 1.0).toJson();

        assertThat(s.path("passes").path("planned").asLong()).isZero();
        assertThat(s.path("passes").path("success_pct").isNull()).isTrue();
        assertThat(s.path("response_ms").path("count").asLong()).isZero();
        assertThat(s.path("response_ms").has("distribution")).isFalse();
        assertThat(s.path("goals").isArray()).isTrue();
        assertThat(s.has("coach")).isFalse();
    }

    @Test
    void simulatorTrackerCountsMapOntoTheSummarysPassOutcomes() {
        SimReport sim = TestReports.sim(new Score(0, 0), 10, new PassCounts(9, 5, 1, 1, 1, 1),
                Map.of("stale", 2L, "superseded", 3L), TestReports.NONE, 1.0);

        ObjectNode s = MatchReport.of(CFG, sim, null, 1.0).toJson();

        assertThat(s.path("passes").path("kicked").asLong()).isEqualTo(9);
        assertThat(s.path("passes").path("completed_teammate").asLong()).isEqualTo(1);
        assertThat(s.path("passes").path("lost").asLong()).isEqualTo(2);
        assertThat(s.path("actions_dropped").asLong()).isEqualTo(5);
        assertThat(s.path("actions_dropped_by_reason").path("stale").asLong()).isEqualTo(2);
    }

    @Test
    void speedComesFromTheSimulatorsOwnPlayingTimeAndItsTickLength() {
        SimReport sim = TestReports.sim(new Score(0, 0), 4000, NO_PASSES, 4.0);
        ObjectNode s = MatchReport.of(CFG, sim, null, 9.0).toJson();

        // 4000 ticks × 25 ms = 100 s simulated in 4 s of play; the 9 s include the processes' start-up
        assertThat(s.path("speed_x").asDouble()).isEqualTo(25.0);
        assertThat(s.path("wall_s").asDouble()).isEqualTo(9.0);
    }

    @Test
    void inProcessAndProcessRunsSayHowTheyRan() {
        SimReport sim = TestReports.sim(new Score(0, 0), 4000, NO_PASSES, 4.0);
        ObjectNode inproc = MatchReport.of(CFG, sim, null, 4.0).playedInProcess(2.0).toJson();
        ObjectNode processes = MatchReport.of(CFG, sim, null, 4.0).withExitCodes(Map.of("sim", 0)).toJson();

        assertThat(inproc.path("engine").asText()).isEqualTo("inproc");
        assertThat(inproc.path("speed_x_cpu").asDouble()).isEqualTo(50.0);
        assertThat(inproc.has("exit_codes")).isFalse();
        assertThat(processes.path("exit_codes").path("sim").asInt()).isZero();
        assertThat(processes.has("engine")).isFalse();
    }

    @Test
    void reportsRoundTripThroughTheirJson(@TempDir Path dir) throws Exception {
        SimReport sim = TestReports.sim(new Score(2, 1), 1200, new PassCounts(8, 6, 1, 1, 0, 0), 1.5);
        CoachReport coach = TestReports.coach(3, 11);
        ReportJson.write(dir.resolve("sim.json"), sim);
        ReportJson.write(dir.resolve("coach.json"), coach);

        assertThat(ReportJson.read(dir.resolve("sim.json"), SimReport.class)).isEqualTo(sim);
        assertThat(ReportJson.read(dir.resolve("coach.json"), CoachReport.class)).isEqualTo(coach);
    }

    @Test
    void humanSummaryNamesScoreSpeedAndPasses() {
        SimReport sim = TestReports.sim(new Score(3, 1), 2400, new PassCounts(4, 3, 0, 1, 0, 0), 3.0);
        String text = SummaryPrinter.human(MatchReport.of(CFG, sim, TestReports.coach(0, 5), 3.0));

        assertThat(text).contains("3 – 1").contains("20.0× real time").contains("5 planned, 4 kicked, 3 completed (75.0 %)");
    }
}
