package org.smas.sim.replay;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.zip.GZIPOutputStream;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.smas.protocol.GameState;
import org.smas.protocol.Side;
import org.smas.sim.RobotView;
import org.smas.sim.WorldSnapshot;
import org.smas.sim.play.Goal;
import org.smas.sim.record.LogHeader;
import org.smas.sim.testing.LogFixtures;
import org.smas.sim.world.World;

/** A log recorded by playing a real match headless, read back tick by tick. */
class RecordedMatchTest {
    /** Seed 6 scores within half a minute (baseline against dmod). */
    private static final long SEED = 6;
    private static final double MINUTES = 0.5;

    @TempDir
    static Path dir;
    private static LogFixtures.Played played;
    private static String text;

    @BeforeAll
    static void playAMatch() throws IOException {
        played = LogFixtures.play(dir.resolve("m.log"), SEED, MINUTES);
        text = Files.readString(played.log());
    }

    @Test
    void everyTickIsWhatTheEngineShowed() throws IOException {
        RecordedMatch m = RecordedMatch.load(played.log());
        assertThat(m.lastTick()).isEqualTo(1200);
        assertThat(m.setup().seed()).isEqualTo(SEED);
        assertThat(m.truncated()).isFalse();
        assertThat(m.note()).isNull();
        assertThat(m.endLine()).startsWith("# end ticks=1200 ");
        for (long t = 1; t <= m.lastTick(); t += 37) {
            assertSame(m.snapshot(t), played.at(t));
        }
        assertSame(m.snapshot(m.lastTick()), played.at(m.lastTick()));
        // kick-off, tossed from the seed: the positions before the first step; west's player 1 (id 6) stands
        // on the axis when west kicks off and back at y = −0.25 when it receives
        assertThat(m.ballX(0)).isZero();
        double westPlayer1Y = new World(SEED).toss() == Side.WEST ? 0.0 : -0.25;
        assertThat(m.robot(0, 6)).containsExactly(-0.5, westPlayer1Y, 0.0);
        assertThat(m.state(0)).isEqualTo(GameState.RUNNING);
        assertThat(m.state(m.lastTick())).isEqualTo(GameState.ENDED);
        assertThat(m.seconds(m.lastTick())).isEqualTo(30.0);
    }

    @Test
    void goalsAndScoreAreTheMatchs() throws IOException {
        RecordedMatch m = RecordedMatch.load(played.log());
        assertThat(played.engine().match().goals()).as("the fixture match scores").isNotEmpty();
        assertThat(m.goals()).isEqualTo(played.engine().match().goals());
        Goal first = m.goals().get(0);
        int w = first.side() == Side.WEST ? 1 : 0;
        // the goal is in the step from its tick to the next
        assertThat(m.scoreWest(first.tick()) + m.scoreEast(first.tick())).isZero();
        assertThat(m.scoreWest(first.tick() + 1)).isEqualTo(w);
        assertThat(m.scoreEast(first.tick() + 1)).isEqualTo(1 - w);
        assertThat(m.goalsBefore(first.tick())).isEmpty();
        assertThat(m.goalsBefore(first.tick() + 1)).containsExactly(first);
        assertThat(m.snapshot(first.tick() + 1).goals()).containsExactly(first);
        String end = "score=" + m.scoreWest(m.lastTick()) + "-" + m.scoreEast(m.lastTick());
        assertThat(m.endLine()).endsWith(end);
        assertThat(played.engine().match().scoreWest()).isEqualTo(m.scoreWest(m.lastTick()));
    }

    @Test
    void aLogCutOffMidLineOpensUpToTheCutWithANote(@TempDir Path tmp) throws IOException {
        Path cut = tmp.resolve("cut.log");
        Files.writeString(cut, text.substring(0, text.length() / 2));
        RecordedMatch whole = RecordedMatch.load(played.log());
        RecordedMatch m = RecordedMatch.load(cut);
        assertThat(m.truncated()).isTrue();
        assertThat(m.endLine()).isNull();
        assertThat(m.lastTick()).isBetween(550L, 650L);
        assertThat(m.note()).startsWith("The log stops at tick " + m.lastTick() + " (")
                .contains("without its end line");
        for (long t = 0; t <= m.lastTick(); t += 50) {
            assertThat(m.snapshot(t)).isEqualTo(whole.snapshot(t));
        }
    }

    @Test
    void aCompressedLogCutOffByAKilledWriterOpens(@TempDir Path tmp) throws IOException {
        Path gz = tmp.resolve("m.log.gz");
        try (OutputStream out = new GZIPOutputStream(Files.newOutputStream(gz))) {
            out.write(text.getBytes(StandardCharsets.UTF_8));
        }
        assertThat(RecordedMatch.load(gz).lastTick()).isEqualTo(1200);
        byte[] bytes = Files.readAllBytes(gz);
        Path cut = tmp.resolve("cut.log.gz");
        Files.write(cut, Arrays.copyOf(bytes, bytes.length / 3));
        RecordedMatch m = RecordedMatch.load(cut);
        assertThat(m.truncated()).isTrue();
        assertThat(m.lastTick()).isBetween(100L, 1100L);
        assertThat(m.note()).contains("without its end line");
    }

    @Test
    void aLogWithoutItsEndLineIsCutOffToo(@TempDir Path tmp) throws IOException {
        Path noEnd = tmp.resolve("noend.log");
        Files.writeString(noEnd, text.substring(0, text.indexOf(LogHeader.END_PREFIX)));
        RecordedMatch m = RecordedMatch.load(noEnd);
        assertThat(m.truncated()).isTrue();
        assertThat(m.endLine()).isNull();
        // without the end line the final frame cannot be told from a tick whose actions were cut off
        assertThat(m.lastTick()).isEqualTo(1199);
    }

    @Test
    void aMatchEndedEarlyOpensWithANote(@TempDir Path tmp) throws IOException {
        LogFixtures.Played early = LogFixtures.play(tmp.resolve("early.log"), SEED, MINUTES, 300);
        RecordedMatch m = RecordedMatch.load(early.log());
        assertThat(m.truncated()).isFalse();
        assertThat(m.lastTick()).isEqualTo(early.engine().match().tick());
        assertThat(m.lastTick()).isBetween(300L, 302L);
        assertThat(m.note()).isEqualTo("The match was ended early, at 0:0" + (m.lastTick() * 25 / 1000) + "."
                + (m.lastTick() * 25 / 100 % 10) + " of 0:30.0.");
    }

    @Test
    void anEndLineThatDisagreesWithTheFramesIsNoted(@TempDir Path tmp) throws IOException {
        Path bad = tmp.resolve("bad.log");
        Files.writeString(bad, text.replaceFirst("# end ticks=1200 score=(\\d+)-(\\d+)", "# end ticks=1200 score=9-9"));
        assertThat(RecordedMatch.load(bad).note()).startsWith("The end line says 9-9; the last frame shows ");
    }

    @Test
    void aFileThatIsNotAMatchLogFailsWithAReason(@TempDir Path tmp) throws IOException {
        Path notes = tmp.resolve("notes.txt");
        Files.writeString(notes, "shopping list\neggs\n");
        assertThatThrownBy(() -> RecordedMatch.load(notes)).isInstanceOf(IllegalArgumentException.class)
                .hasMessageStartingWith("not a smas match log");
        Path empty = tmp.resolve("empty.log");
        Files.writeString(empty, "");
        assertThatThrownBy(() -> RecordedMatch.load(empty)).hasMessageStartingWith("not a smas match log");
        Path noSeed = tmp.resolve("noseed.log");
        Files.writeString(noSeed, text.replaceFirst("# seed=6\n", ""));
        assertThatThrownBy(() -> RecordedMatch.load(noSeed)).hasMessage("log header lacks 'seed'");
    }

    @Test
    void aLogWithNothingAfterItsHeaderFails(@TempDir Path tmp) throws IOException {
        Path header = tmp.resolve("header.log");
        Files.writeString(header, text.substring(0, text.indexOf("CH 1;")));
        assertThatThrownBy(() -> RecordedMatch.load(header)).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("stops before its first tick");
    }

    @Test
    void aDamagedFrameFailsWithItsTick(@TempDir Path tmp) throws IOException {
        String[] lines = text.split("\n", -1);
        int frames = 0;
        for (int i = 0; i < lines.length; i++) {
            if (lines[i].startsWith("CH 1;") && frames++ == 40) {
                lines[i] = "CH 1;TAG 40;SCR 0 0;ID 5 3 zero 0.0 0.0;";
                break;
            }
        }
        Path bad = tmp.resolve("damaged.log");
        Files.writeString(bad, String.join("\n", lines));
        assertThatThrownBy(() -> RecordedMatch.load(bad)).isInstanceOf(IllegalArgumentException.class)
                .hasMessageStartingWith("tick 40: unreadable frame line");
        Path shuffled = tmp.resolve("shuffled.log");
        Files.writeString(shuffled, text.replaceFirst("CH 1;TAG 7;SCR 0 0;GM 1;TK 7 ", "CH 1;TAG 8;SCR 0 0;GM 1;TK 8 "));
        assertThatThrownBy(() -> RecordedMatch.load(shuffled)).hasMessage("frame of tick 8 where tick 7 was expected");
        Path missing = tmp.resolve("missing.log");
        Files.writeString(missing, text.replaceFirst("(CH 1;TAG 3;[^\n]*)ID 15 [^;]*;", "$1"));
        assertThatThrownBy(() -> RecordedMatch.load(missing)).hasMessage("tick 3: the frame lacks object 15");
    }

    @Test
    void ticksOutsideTheLogAreRefused() throws IOException {
        RecordedMatch m = RecordedMatch.load(played.log());
        assertThatThrownBy(() -> m.snapshot(1201)).isInstanceOf(IndexOutOfBoundsException.class);
        assertThatThrownBy(() -> m.scoreWest(-1)).isInstanceOf(IndexOutOfBoundsException.class);
        assertThatThrownBy(() -> m.robot(0, 5)).hasMessage("not a robot id: 5");
    }

    private static void assertSame(WorldSnapshot replayed, WorldSnapshot live) {
        assertThat(replayed.time().tick()).isEqualTo(live.time().tick());
        assertThat(replayed.ball().x()).isEqualTo(live.ball().x());
        assertThat(replayed.ball().y()).isEqualTo(live.ball().y());
        assertThat(replayed.score().west()).isEqualTo(live.score().west());
        assertThat(replayed.score().east()).isEqualTo(live.score().east());
        assertThat(replayed.goals()).isEqualTo(live.goals());
        assertThat(replayed.time().totalTicks()).isEqualTo(live.time().totalTicks());
        assertThat(replayed.robots()).hasSize(10);
        for (int i = 0; i < 10; i++) {
            RobotView a = replayed.robots().get(i);
            RobotView b = live.robots().get(i);
            assertThat(a.id()).isEqualTo(b.id());
            assertThat(a.side()).isEqualTo(b.side());
            assertThat(new double[] {a.x(), a.y(), a.heading()}).containsExactly(b.x(), b.y(), b.heading());
        }
    }
}
