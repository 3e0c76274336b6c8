package org.smas.match.tournament;

import java.io.PrintStream;
import java.time.Duration;
import java.util.function.LongSupplier;

/**
 * Matches done and time left: a bar redrawn in place on a terminal, one plain line per match elsewhere (CI
 * logs). Thread-safe: the tournament's jobs report to it as their matches end.
 */
public final class Progress {
    private static final int BAR = 30;
    private final PrintStream out;
    private final boolean terminal;
    private final LongSupplier nanos;
    private final String name;
    private int total;
    private int done;
    private int failed;
    private long start;

    public Progress(PrintStream out, boolean terminal, LongSupplier nanos) {
        this(out, terminal, nanos, "tournament");
    }

    /** @param name what the plain lines start with ({@code tournament}, {@code league}) */
    public Progress(PrintStream out, boolean terminal, LongSupplier nanos, String name) {
        this.out = out;
        this.terminal = terminal;
        this.nanos = nanos;
        this.name = name;
    }

    /** A bar on the terminal when there is one ({@code System.console() != null}), else plain lines. */
    public static Progress forConsole(PrintStream out) {
        return new Progress(out, System.console() != null, System::nanoTime);
    }

    public synchronized void start(int matches) {
        total = matches;
        done = 0;
        failed = 0;
        start = nanos.getAsLong();
        if (terminal) {
            draw();
        }
    }

    /** A match ended; {@code what} says which and how (e.g. {@code coached seed 7: 2-1}). */
    public synchronized void ended(String what, boolean ok) {
        done++;
        if (!ok) {
            failed++;
        }
        if (terminal) {
            if (!ok) {
                out.print("\r\033[K");
                out.println(name + ": " + what);
            }
            draw();
            if (done == total) {
                out.println();
            }
        } else {
            out.println(name + ": " + done + "/" + total + " " + what + left());
        }
        out.flush();
    }

    /** Matches ended so far, and of how many. */
    public synchronized String count() {
        return done + " of " + total;
    }

    private void draw() {
        int filled = total == 0 ? BAR : (int) ((long) BAR * done / total);
        out.print("\r[" + "#".repeat(filled) + ".".repeat(BAR - filled) + "] " + done + "/" + total + " matches"
                + (failed > 0 ? ", " + failed + " failed" : "") + left() + "\033[K");
        out.flush();
    }

    /** {@code , 3m20s left} once a match has ended; nothing before. */
    String left() {
        if (done == 0 || done >= total) {
            return done >= total && total > 0 ? ", done in " + format(elapsed()) : "";
        }
        Duration each = elapsed().dividedBy(done);
        return ", " + format(each.multipliedBy(total - done)) + " left";
    }

    private Duration elapsed() {
        return Duration.ofNanos(nanos.getAsLong() - start);
    }

    static String format(Duration d) {
        long s = Math.max(0, (d.toMillis() + 500) / 1000);
        if (s >= 3600) {
            return String.format("%dh%02dm", s / 3600, s / 60 % 60);
        }
        if (s >= 60) {
            return String.format("%dm%02ds", s / 60, s % 60);
        }
        return s + "s";
    }
}
