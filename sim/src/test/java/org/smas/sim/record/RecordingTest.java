package org.smas.sim.record;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.io.StringReader;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.smas.protocol.ProtocolCodec;
import org.smas.sim.play.Match;
import org.smas.sim.play.MatchSetup;
import org.smas.sim.play.TeamKind;
import org.smas.sim.replay.ReplayReport;
import org.smas.sim.replay.ReplayVerifier;
import org.smas.sim.testing.ChaserRoster;

class RecordingTest {
    private static final ProtocolCodec CODEC = new ProtocolCodec();

    static String record(long seed, double minutes) throws IOException {
        return record(seed, minutes, Long.MAX_VALUE);
    }

    /** Records a match, ended early after {@code stopAfter} ticks. */
    static String record(long seed, double minutes, long stopAfter) throws IOException {
        MatchSetup setup = MatchSetup.of(seed, minutes, TeamKind.BASELINE, TeamKind.DMOD);
        return record(setup, new ChaserRoster(setup), stopAfter);
    }

    /** Records a match of {@code pilots}, ended early after {@code stopAfter} ticks. */
    private static String record(MatchSetup setup, java.util.function.IntFunction<org.smas.sim.play.Pilot> pilots,
                                 long stopAfter) throws IOException {
        StringWriter out = new StringWriter();
        MatchRecorder rec = new MatchRecorder(out, CODEC, new LogHeader(setup, null, "test"));
        Match match = new Match(setup, pilots);
        while (!match.finished() && match.tick() < stopAfter) {
            match.decide();
            rec.recordTick(match);
            match.advance();
        }
        rec.finish(match);
        return out.toString();
    }

    static ReplayReport replay(String log) throws IOException {
        try (MatchLogReader reader = new MatchLogReader(new StringReader(log))) {
            return new ReplayVerifier(CODEC, ChaserRoster::create).verify(reader, null);
        }
    }

    @Test
    void sameSeedWritesTheSameBytesAndADifferentSeedDoesNot() throws IOException {
        String a = record(7, 0.5);
        String b = record(7, 0.5);
        String c = record(8, 0.5);
        assertThat(a).isEqualTo(b);
        assertThat(a).isNotEqualTo(c);
        assertThat(a).startsWith(LogHeader.MAGIC + "\n# seed=7\n");
        // 1200 ticks of one frame and ten actions, the final frame and the end line
        long frames = a.lines().filter(l -> l.startsWith("CH 1;")).count();
        long actions = a.lines().filter(l -> l.startsWith("CH 7;")).count();
        assertThat(frames).isEqualTo(1201);
        assertThat(actions).isEqualTo(12000);
        assertThat(a).doesNotContain("sentMicros").endsWith("\n");
    }

    @Test
    void aRecordedMatchReplaysExactly() throws IOException {
        String log = record(3, 0.5);
        ReplayReport report = replay(log);
        assertThat(report.matches()).as(report.describe()).isTrue();
        assertThat(report.truncated()).isFalse();
        assertThat(report.ticksVerified()).isEqualTo(1200);
        assertThat(report.describe()).startsWith("replay OK: 1200 ticks");
    }

    @Test
    void aTamperedFrameIsReportedWithItsTickAndObject() throws IOException {
        String log = record(3, 0.5);
        String[] lines = log.split("\n", -1);
        int target = -1;
        int frames = 0;
        for (int i = 0; i < lines.length; i++) {
            if (lines[i].startsWith("CH 1;") && frames++ == 500) {
                target = i;
                break;
            }
        }
        // move robot 9 by a little in frame 500
        String line = lines[target];
        int at = line.indexOf("ID 9 1 ");
        int xStart = at + "ID 9 1 ".length();
        int xEnd = line.indexOf(' ', xStart);
        double x = Double.parseDouble(line.substring(xStart, xEnd));
        lines[target] = line.substring(0, xStart) + (x + 0.001) + line.substring(xEnd);
        ReplayReport report = replay(String.join("\n", lines));
        assertThat(report.matches()).isFalse();
        assertThat(report.divergence().tick()).isEqualTo(500);
        assertThat(report.divergence().objectId()).isEqualTo(9);
        assertThat(report.ticksVerified()).isEqualTo(500);
    }

    @Test
    void aTamperedActionOfABuiltInRobotIsReported() throws IOException {
        String log = record(3, 0.2);
        String tampered = log.replaceFirst("CH 7;TAG 77;ID 12 ([^ ]+) ", "CH 7;TAG 77;ID 12 1.5 ");
        assertThat(tampered).isNotEqualTo(log);
        ReplayReport report = replay(tampered);
        assertThat(report.divergence().tick()).isEqualTo(77);
        assertThat(report.divergence().objectId()).isEqualTo(12);
    }

    @Test
    void aMatchEndedEarlyReplaysUpToItsLastTick() throws IOException {
        String log = record(3, 0.5, 345);
        assertThat(log).contains("# end ticks=345 ");
        ReplayReport report = replay(log);
        assertThat(report.matches()).as(report.describe()).isTrue();
        assertThat(report.truncated()).isFalse();
        assertThat(report.ticksVerified()).isEqualTo(345);
    }

    @Test
    void aTruncatedLogIsReportedNotFailed() throws IOException {
        String log = record(5, 0.5);
        // cut in the middle of a line, as a killed writer would leave it
        String cut = log.substring(0, log.length() * 2 / 3);
        ReplayReport report = replay(cut);
        assertThat(report.matches()).isTrue();
        assertThat(report.truncated()).isTrue();
        assertThat(report.ticksVerified()).isBetween(700L, 900L);
        assertThat(report.describe()).startsWith("log ends at tick " + report.ticksVerified() + " (truncated)");
    }

    @Test
    void aCompressedLogCutOffByAKilledWriterReplaysAsTruncated(@TempDir Path dir) throws IOException {
        MatchSetup setup = MatchSetup.of(6, 0.5, TeamKind.BASELINE, TeamKind.DMOD);
        Path file = dir.resolve("m.log.gz");
        MatchRecorder rec = MatchRecorder.open(file, CODEC, new LogHeader(setup, null, "test"));
        Match match = new Match(setup, new ChaserRoster(setup));
        while (!match.finished()) {
            match.decide();
            rec.recordTick(match);
            match.advance();
        }
        rec.finish(match);
        try (MatchLogReader reader = MatchLogReader.open(file)) {
            ReplayReport whole = new ReplayVerifier(CODEC, ChaserRoster::create).verify(reader, null);
            assertThat(whole.matches()).as(whole.describe()).isTrue();
            assertThat(whole.truncated()).isFalse();
        }
        byte[] bytes = Files.readAllBytes(file);
        Path cut = dir.resolve("cut.log.gz");
        Files.write(cut, Arrays.copyOf(bytes, bytes.length / 2));
        try (MatchLogReader reader = MatchLogReader.open(cut)) {
            ReplayReport half = new ReplayVerifier(CODEC, ChaserRoster::create).verify(reader, null);
            assertThat(half.matches()).as(half.describe()).isTrue();
            assertThat(half.truncated()).isTrue();
            assertThat(half.ticksVerified()).isBetween(100L, 1199L);
        }
    }

    @Test
    void aLogWithoutItsEndLineIsTruncatedEvenWhenLinesAreWhole() throws IOException {
        String log = record(5, 0.1);
        String noEnd = log.substring(0, log.indexOf(LogHeader.END_PREFIX));
        ReplayReport report = replay(noEnd);
        assertThat(report.truncated()).isTrue();
        assertThat(report.matches()).isTrue();
    }
    @Test
    void aPassKickCarriesItsPassLabelAndTheRecordReplaysAsAnOldOneDoes() throws IOException {
        // remote west: robot 9 runs at the ball and kicks when close, each kick a pass to 7; the rest stand
        MatchSetup setup = MatchSetup.of(4, 0.1, TeamKind.REMOTE, TeamKind.DMOD);
        StringWriter out = new StringWriter();
        MatchRecorder rec = new MatchRecorder(out, CODEC, new LogHeader(setup, null, "test"));
        ChaserRoster roster = new ChaserRoster(setup);
        Match match = new Match(setup, roster);
        while (!match.finished()) {
            var me = match.frame().object(9);
            var ball = match.frame().object(org.smas.protocol.ObjectIds.BALL);
            double dx = ball.x() - me.x();
            double dy = ball.y() - me.y();
            roster.relayed(9).set(new org.smas.sim.play.RobotCommand(Math.atan2(dy, dx), 1.0, dx * dx + dy * dy < 0.01));
            match.decide();
            rec.recordTick(match, java.util.List.of(), id -> id == 9 ? 7 : 0);
            match.advance();
        }
        rec.finish(match);
        String log = out.toString();
        var nine = log.lines().filter(l -> l.startsWith("CH 7;") && l.contains(";ID 9 ")).toList();
        // only a kick carries the label, and every kick of 9 here is a pass
        assertThat(nine).filteredOn(l -> l.contains("PS 7;")).isNotEmpty().allMatch(l -> l.contains(" 11;PS 7;"));
        assertThat(nine).filteredOn(l -> !l.contains(" 11;")).noneMatch(l -> l.contains("PS"));
        assertThat(log.lines().filter(l -> l.startsWith("CH 7;") && !l.contains(";ID 9 "))).noneMatch(l -> l.contains("PS"));
        ReplayReport report = replay(log);
        assertThat(report.matches()).as(report.describe()).isTrue();
        // the same record without its labels (as written before them) replays the same
        ReplayReport old = replay(log.replace("PS 7;", ""));
        assertThat(old.matches()).as(old.describe()).isTrue();
        assertThat(old.ticksVerified()).isEqualTo(report.ticksVerified()).isEqualTo(240);
        try (MatchLogReader reader = new MatchLogReader(new StringReader(log))) {
            assertThat(org.smas.sim.replay.RecordedMatch.read(reader).lastTick()).isEqualTo(240);
        }
    }

    /** Robot 7 (remote west) labelled "keeper" from tick 0, a label to clean from tick 100, none from tick 200. */
    private static String recordWithLabels(boolean labelled) throws IOException {
        MatchSetup setup = MatchSetup.of(4, 0.1, TeamKind.REMOTE, TeamKind.DMOD);
        ChaserRoster base = new ChaserRoster(setup);
        long[] seen = {0};
        java.util.function.IntFunction<org.smas.sim.play.Pilot> pilots = id -> {
            org.smas.sim.play.Pilot p = base.apply(id);
            return id != 7 || !labelled ? p : new org.smas.sim.play.Pilot() {
                @Override
                public org.smas.sim.play.RobotCommand decide(org.smas.protocol.VisionFrame frame) {
                    seen[0] = frame.tick();
                    return p.decide(frame);
                }

                @Override
                public String displayString() {
                    // cleaned as every pilot gives it (the team's host cleans it)
                    return seen[0] < 100 ? "keeper"
                            : seen[0] < 200 ? org.smas.sim.play.DisplayString.clean("marks\n9 \u00fcber") : null;
                }
            };
        };
        return record(setup, pilots, Long.MAX_VALUE);
    }

    @Test
    void aDisplayStringIsRecordedWhenItChangesShownFromTheNextFrameAndTheRecordStillVerifies() throws IOException {
        String log = recordWithLabels(true);
        assertThat(log.lines().filter(DisplayLine::isOne))
                .containsExactly("DS 0 7 keeper", "DS 100 7 marks?9 ?ber", "DS 200 7");
        // only those lines are added: without labels the same match writes the rest byte for byte
        assertThat(log.lines().filter(l -> !DisplayLine.isOne(l)).toList())
                .isEqualTo(recordWithLabels(false).lines().toList());
        ReplayReport report = replay(log);
        assertThat(report.matches()).as(report.describe()).isTrue();
        assertThat(report.ticksVerified()).isEqualTo(240);
        try (MatchLogReader reader = new MatchLogReader(new StringReader(log))) {
            org.smas.sim.replay.RecordedMatch m = org.smas.sim.replay.RecordedMatch.read(reader);
            assertThat(m.snapshot(0).robot(7).displayString()).isEmpty();
            assertThat(m.snapshot(1).robot(7).displayString()).isEqualTo("keeper");
            assertThat(m.snapshot(100).robot(7).displayString()).isEqualTo("keeper");
            assertThat(m.snapshot(101).robot(7).displayString()).isEqualTo("marks?9 ?ber");
            assertThat(m.snapshot(201).robot(7).displayString()).isEmpty();
            assertThat(m.snapshot(101).robot(8).displayString()).isEmpty();
        }
        // a display line of another tick is a bad record, named as such
        ReplayReport bad = replay(log.replace("DS 100 7 ", "DS 99 7 "));
        assertThat(bad.matches()).isFalse();
        assertThat(bad.describe()).contains("display-string line");
    }
}
