package org.smas.match.cli;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.util.concurrent.atomic.AtomicLong;
import org.junit.jupiter.api.Test;
import org.smas.report.MatchStatus;
import org.smas.report.Score;

class StatusLineTest {
    private final ByteArrayOutputStream bytes = new ByteArrayOutputStream();
    private final PrintStream out = new PrintStream(bytes, true, StandardCharsets.UTF_8);
    private final AtomicLong now = new AtomicLong();

    private static MatchStatus at(long tick, int west, long kicked) {
        return new MatchStatus("running", tick, 144_000, 25, new Score(west, 0), kicked, kicked);
    }

    private String text() {
        return bytes.toString(StandardCharsets.UTF_8);
    }

    @Test
    void namesTheClockTheScoreAndThePasses() {
        assertThat(StatusLine.format(at(30_200, 2, 5)))
                .isEqualTo("12:35 / 60:00 running  west 2 – 0 east  passes 5 kicked, 5 completed");
    }

    @Test
    void onATerminalEveryStatusRewritesOneLine() {
        StatusLine line = new StatusLine(out, true, now::get);
        line.accept(at(400, 10, 0));
        line.accept(at(800, 1, 0));
        line.finish();

        assertThat(text()).doesNotContain("\n" + "0:10").startsWith("\r0:10 / 60:00")
                .contains("\r0:20 / 60:00").endsWith(System.lineSeparator());
        // the shorter second line blanks what is left of the first
        assertThat(text().split("\r")[2]).startsWith("0:20").contains("west 1 – 0 east").contains("completed ");
    }

    @Test
    void elsewhereAPlainLineEveryTenSecondsOfWallTime() {
        StatusLine line = new StatusLine(out, false, now::get);
        for (int s = 0; s <= 25; s++) {
            now.set(s * 1_000_000_000L);
            line.accept(at(s * 40L, 0, 0));
        }
        line.finish();

        assertThat(text()).doesNotContain("\r").isEqualTo(String.join(System.lineSeparator(),
                "0:00 / 60:00 running  west 0 – 0 east  passes 0 kicked, 0 completed",
                "0:10 / 60:00 running  west 0 – 0 east  passes 0 kicked, 0 completed",
                "0:20 / 60:00 running  west 0 – 0 east  passes 0 kicked, 0 completed", ""));
    }
}
