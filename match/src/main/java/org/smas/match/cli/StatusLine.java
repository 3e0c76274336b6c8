package org.smas.match.cli;

import java.io.PrintStream;
import java.time.Duration;
import java.util.Locale;
import java.util.function.Consumer;
import java.util.function.LongSupplier;
import org.smas.report.MatchStatus;

/**
 * The live status of a headless match for a person: on a terminal one line that each status rewrites in
 * place ({@code \r}); elsewhere (a pipe, a CI log) a plain line every {@link #PLAIN_PERIOD} of wall time, so
 * a log does not fill with them. Thread-safe.
 */
public final class StatusLine implements Consumer<MatchStatus> {
    /** How often a plain line is written when the output is not a terminal. */
    public static final Duration PLAIN_PERIOD = Duration.ofSeconds(10);

    private final PrintStream out;
    private final boolean terminal;
    private final LongSupplier clock;
    private long nextPlain;
    private boolean plainStarted;
    private int shownLength;

    StatusLine(PrintStream out, boolean terminal, LongSupplier clock) {
        this.out = out;
        this.terminal = terminal;
        this.clock = clock;
    }

    /** A status line on {@code out}; {@code terminal} whether it is one (then the line updates in place). */
    public static StatusLine on(PrintStream out, boolean terminal) {
        return new StatusLine(out, terminal, System::nanoTime);
    }

    @Override
    public synchronized void accept(MatchStatus s) {
        String line = format(s);
        if (terminal) {
            // pad over what a longer line before left on the screen
            out.print("\r" + line + " ".repeat(Math.max(0, shownLength - line.length())));
            out.flush();
            shownLength = line.length();
            return;
        }
        long now = clock.getAsLong();
        if (!plainStarted || now - nextPlain >= 0) {
            plainStarted = true;
            nextPlain = now + PLAIN_PERIOD.toNanos();
            out.println(line);
        }
    }

    /** Ends the updating line, so what follows starts on a line of its own. */
    public synchronized void finish() {
        if (terminal && shownLength > 0) {
            out.println();
            shownLength = 0;
        }
    }

    /** E.g. {@code 12:34 / 60:00 running  west 2 – 1 east  passes 5 kicked, 4 completed}. */
    static String format(MatchStatus s) {
        return String.format(Locale.ROOT, "%s / %s %s  west %d – %d east  passes %d kicked, %d completed",
                clock(s.seconds()), clock(s.totalSeconds()), s.state(), s.score().west(), s.score().east(),
                s.passesKicked(), s.passesCompleted());
    }

    private static String clock(double seconds) {
        long s = (long) Math.floor(seconds);
        return String.format(Locale.ROOT, "%d:%02d", s / 60, s % 60);
    }
}
