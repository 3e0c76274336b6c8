package org.smas.sim.replay;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.smas.sim.testing.LogFixtures;
import picocli.CommandLine;

/** {@code smas replay LOG [--view]}: what it prints and returns, with a stand-in window. */
class ReplayMainTest {
    @TempDir
    static Path dir;
    private static Path log;

    /** Records what it was asked to show instead of opening a window. */
    static final class FakeWindow implements ReplayWindow {
        final String displayProblem;
        final List<RecordedMatch> shown = new ArrayList<>();
        ReplaySpeed speed;
        int displayChecks;

        FakeWindow(String displayProblem) {
            this.displayProblem = displayProblem;
        }

        @Override
        public String displayProblem() {
            displayChecks++;
            return displayProblem;
        }

        @Override
        public void showAndWait(RecordedMatch match, Path file, ReplaySpeed s) {
            shown.add(match);
            speed = s;
        }
    }

    record Run(int code, String out, String err) {
    }

    @BeforeAll
    static void record() throws IOException {
        log = LogFixtures.play(dir.resolve("m.log"), 6, 0.25).log();
    }

    static Run run(FakeWindow w, String... args) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        PrintStream oldOut = System.out;
        PrintStream oldErr = System.err;
        int code;
        try {
            System.setOut(new PrintStream(out, true, StandardCharsets.UTF_8));
            System.setErr(new PrintStream(err, true, StandardCharsets.UTF_8));
            code = new CommandLine(new ReplayMain(() -> Optional.ofNullable(w))).execute(args);
        } finally {
            System.setOut(oldOut);
            System.setErr(oldErr);
        }
        return new Run(code, out.toString(StandardCharsets.UTF_8), err.toString(StandardCharsets.UTF_8));
    }

    @Test
    void withoutViewItStillVerifiesHeadless() {
        FakeWindow w = new FakeWindow(null);
        Run r = run(w, log.toString());
        assertThat(r.code()).as(r.err()).isZero();
        assertThat(r.out()).startsWith("replay OK: 600 ticks match, score ").endsWith(System.lineSeparator());
        assertThat(r.out().lines()).hasSize(1);
        assertThat(w.displayChecks).isZero();
        assertThat(w.shown).isEmpty();
    }

    @Test
    void viewOpensTheLoadedLogAtTheSpeedAsked() {
        FakeWindow w = new FakeWindow(null);
        Run r = run(w, log.toString(), "--view", "--speed", "4");
        assertThat(r.code()).as(r.err()).isZero();
        assertThat(r.err()).isEmpty();
        assertThat(w.shown).hasSize(1);
        assertThat(w.shown.get(0).lastTick()).isEqualTo(600);
        assertThat(w.speed).isEqualTo(ReplaySpeed.X4);
    }

    @Test
    void aCutOffLogOpensWithItsNote() throws IOException {
        String text = Files.readString(log);
        Path cut = dir.resolve("cut.log");
        Files.writeString(cut, text.substring(0, text.length() / 2));
        FakeWindow w = new FakeWindow(null);
        Run r = run(w, cut.toString(), "--view");
        assertThat(r.code()).isZero();
        assertThat(w.shown).hasSize(1);
        assertThat(w.shown.get(0).truncated()).isTrue();
        assertThat(r.err()).startsWith("smas replay: " + cut + ": The log stops at tick ").contains("without its end line");
        assertThat(r.err().lines()).hasSize(1);
    }

    @Test
    void headlessAGzNameOnDataThatIsNotGzipFailsWithExit2AndOneLine() throws IOException {
        Path fakeGz = dir.resolve("plain.log.gz");
        Files.copy(log, fakeGz, java.nio.file.StandardCopyOption.REPLACE_EXISTING);
        Run r = run(new FakeWindow(null), fakeGz.toString());
        assertThat(r.code()).isEqualTo(2);
        assertThat(r.err()).isEqualTo("smas replay: " + fakeGz + ": cannot read it: its name ends in .gz but it is "
                + "not gzip data (Not in GZIP format)" + System.lineSeparator());
        // gzip data cut in the middle (a killed writer): the recorded ticks up to the cut, no stack trace
        Path cutGz = dir.resolve("cut.log.gz");
        try (var out = new java.util.zip.GZIPOutputStream(Files.newOutputStream(cutGz))) {
            out.write(Files.readAllBytes(log));
        }
        byte[] whole = Files.readAllBytes(cutGz);
        Files.write(cutGz, java.util.Arrays.copyOf(whole, whole.length / 2));
        Run cut = run(new FakeWindow(null), cutGz.toString());
        assertThat(cut.code()).as(cut.err()).isZero();
        assertThat(cut.out()).contains("(truncated): no '# end' line");
        assertThat(cut.err()).doesNotContain("\tat ");
    }

    @Test
    void headlessTheEndLineMustSayTheReplaysTicksAndScore() throws IOException {
        List<String> lines = Files.readAllLines(log);
        String end = lines.get(lines.size() - 1);
        assertThat(end).matches("# end ticks=\\d+ score=\\d+-\\d+");
        long ticks = Long.parseLong(end.replaceAll("# end ticks=(\\d+) .*", "$1"));
        for (String bad : List.of(end.replace("ticks=" + ticks, "ticks=" + (ticks * 10)),
                end.replace("ticks=" + ticks, "ticks=" + (ticks / 10)), end.replaceAll("score=\\d+-", "score=9-"),
                "# end")) {
            Path f = dir.resolve("bad-end.log");
            List<String> changed = new ArrayList<>(lines);
            changed.set(changed.size() - 1, bad);
            Files.write(f, changed);
            Run r = run(new FakeWindow(null), f.toString());
            assertThat(r.code()).as(bad).isEqualTo(1);
            assertThat(r.out()).as(bad).contains("replay DIVERGES").contains("end line '" + bad + "'");
        }
        // no end line at all: every recorded tick is still checked, and the report says the end line is missing
        Path f = dir.resolve("no-end.log");
        Files.write(f, lines.subList(0, lines.size() - 1));
        Run r = run(new FakeWindow(null), f.toString());
        assertThat(r.out()).contains("(truncated): no '# end' line");
    }

    @Test
    void aFileThatIsNotALogFailsInOneLineBeforeAnyWindow() throws IOException {
        Path notes = dir.resolve("notes.txt");
        Files.writeString(notes, "not a log\n");
        FakeWindow w = new FakeWindow(null);
        Run r = run(w, notes.toString(), "--view");
        assertThat(r.code()).isEqualTo(2);
        assertThat(r.err()).isEqualTo("smas replay: " + notes + ": not a smas match log (first line must be '# smas-log 1')"
                + System.lineSeparator());
        assertThat(w.shown).isEmpty();
        assertThat(w.displayChecks).isZero();
        Path fakeGz = dir.resolve("notes.log.gz");
        Files.writeString(fakeGz, "not gzip\n");
        Run gz = run(w, fakeGz.toString(), "--view");
        assertThat(gz.code()).isEqualTo(2);
        assertThat(gz.err()).startsWith("smas replay: " + fakeGz + ": cannot read it: ");
        assertThat(gz.err().lines()).hasSize(1);
        Run missing = run(w, dir.resolve("nope.log").toString(), "--view");
        assertThat(missing.code()).isEqualTo(2);
        assertThat(missing.err()).isEqualTo("smas replay: cannot read " + dir.resolve("nope.log") + System.lineSeparator());
        assertThat(w.shown).isEmpty();
    }

    @Test
    void noDisplayFailsInOneLine() {
        FakeWindow w = new FakeWindow("DISPLAY is not set");
        Run r = run(w, log.toString(), "--view");
        assertThat(r.code()).isEqualTo(2);
        assertThat(r.err()).isEqualTo("smas replay: --view needs a display: DISPLAY is not set" + System.lineSeparator());
        assertThat(w.shown).isEmpty();
    }

    @Test
    void badOptionsFailWithExit2() {
        FakeWindow w = new FakeWindow(null);
        Run speed = run(w, log.toString(), "--view", "--speed", "3");
        assertThat(speed.code()).isEqualTo(2);
        assertThat(speed.err()).contains("--speed: speed must be one of");
        Run fcl = run(w, log.toString(), "--view", "--fcl-dir", dir.toString());
        assertThat(fcl.code()).isEqualTo(2);
        assertThat(fcl.err()).contains("--fcl-dir is for verifying");
        assertThat(w.shown).isEmpty();
        Run none = run(null, log.toString(), "--view");
        assertThat(none.code()).isEqualTo(2);
        assertThat(none.err()).contains("no replay viewer in this jar");
    }

    @Test
    void helpNamesTheViewAndItsKeys() {
        Run r = run(new FakeWindow(null), "--help");
        assertThat(r.code()).isZero();
        assertThat(r.out()).contains("--view", "--speed", "Space play/pause", "Exit codes");
    }
}
