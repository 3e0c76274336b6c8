package org.smas.sim.record;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.io.StringReader;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.smas.protocol.ProtocolCodec;
import org.smas.protocol.SupportSpot;
import org.smas.sim.WorldSnapshot;
import org.smas.sim.plan.CoachPlan;
import org.smas.sim.replay.RecordedMatch;
import org.smas.sim.replay.ReplayVerifier;
import org.smas.sim.team.TeamRoster;
import org.smas.sim.testing.LogFixtures;

/**
 * The coach's instruction copies on the record: a scripted coach answers every frame of an in-process match (as
 * {@code InMemoryLinks} does), orders a pass with a support spot at tick 100 and ends it at tick 200. The log holds
 * exactly the two decisions at their ticks, replays, and the viewer's model and the live snapshots show the plan.
 */
class InstructionRecordTest {
    private static final long ORDER = LogFixtures.PASS_ORDERED;
    private static final long END = LogFixtures.PASS_ENDED;

    @Test
    void theDecisionsAreRecordedAtTheirTicksAndReplayed(@TempDir Path dir) throws IOException {
        Path log = dir.resolve("match.log");
        List<WorldSnapshot> live = LogFixtures.playCoached(log);
        String text = Files.readString(log);
        List<String> lines = text.lines().toList();
        List<String> copies = lines.stream().filter(l -> l.startsWith("CH 2;")).toList();
        assertThat(copies).containsExactly(
                "CH 2;TAG 100;IC 100;GS 5 7;ID 9 3 7;ID 7 5 9;SP 8 0.4 -0.3;",
                "CH 2;TAG 200;IC 200;GS 0 0;ID 9 6 0;ID 7 2 0;");
        // after the tick's ten actions, before the next frame
        int at = lines.indexOf(copies.get(0));
        assertThat(lines.get(at - 11)).startsWith("CH 1;TAG 100;");
        assertThat(lines.get(at + 1)).startsWith("CH 1;TAG 101;");
        // the same match twice: the same bytes
        LogFixtures.playCoached(dir.resolve("again.log"));
        assertThat(Files.readString(dir.resolve("again.log"))).isEqualTo(text);

        try (MatchLogReader reader = new MatchLogReader(new StringReader(text))) {
            var report = new ReplayVerifier(new ProtocolCodec(), TeamRoster::of).verify(reader, null);
            assertThat(report.matches()).as(report.describe()).isTrue();
        }

        RecordedMatch recorded = RecordedMatch.load(log);
        assertThat(recorded.plan(ORDER - 1)).isEqualTo(CoachPlan.NONE);
        CoachPlan plan = recorded.plan(ORDER);
        assertThat(plan.pass()).isEqualTo(new CoachPlan.PlannedPass(9, 7, ORDER));
        assertThat(plan.spots()).containsExactly(new SupportSpot(8, 0.4, -0.3));
        assertThat(recorded.plan(END - 1)).isEqualTo(plan);
        assertThat(recorded.plan(END)).isEqualTo(CoachPlan.NONE);
        assertThat(recorded.snapshot(150).plan()).isEqualTo(plan);

        // the live model: the snapshot after tick 100 is played carries the plan, the one after 200 none
        assertThat(live.stream().filter(s -> s.time().tick() == ORDER + 1).findFirst().orElseThrow().plan()).isEqualTo(plan);
        assertThat(live.stream().filter(s -> s.time().tick() == END + 1).findFirst().orElseThrow().plan().isEmpty()).isTrue();
    }

    @Test
    void aLogWithoutInstructionsReadsWithNoPlan() throws IOException {
        String old = RecordingTest.record(3, 0.125);
        try (MatchLogReader reader = new MatchLogReader(new StringReader(old))) {
            RecordedMatch m = RecordedMatch.read(reader);
            for (long t = 0; t <= m.lastTick(); t += 50) {
                assertThat(m.plan(t)).isEqualTo(CoachPlan.NONE);
            }
        }
        assertThat(RecordingTest.replay(old).matches()).isTrue();
    }
}
