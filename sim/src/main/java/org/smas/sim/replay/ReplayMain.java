package org.smas.sim.replay;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Optional;
import java.util.concurrent.Callable;
import java.util.function.Supplier;
import org.smas.protocol.ProtocolCodec;
import org.smas.sim.record.MatchLogReader;
import org.smas.sim.team.TeamRoster;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/**
 * {@code smas replay LOG}: re-simulates a recorded match headless and checks every frame. Exit 0 when
 * everything present in the log matches (a truncated tail is reported, not an error), 1 on a divergence,
 * 2 when the log cannot be read.
 *
 * <p>{@code smas replay LOG --view} instead opens the log in a window to watch it (play, pause, step, seek,
 * speed); exit 0 when the window is closed, 2 when the log cannot be read or no window can open.
 */
@Command(name = "smas replay", mixinStandardHelpOptions = true, sortOptions = false,
        description = {"Re-simulates a match log headless and verifies every frame and built-in action",
            "(the coach's recorded instructions are checked to be readable, not re-simulated).",
            "With --view, opens the log in a window to watch it instead, with the coach's pass",
            "orders and support spots as recorded."},
        footer = {"",
            "Exit codes: 0 the log replays exactly (a cut-off log: up to where it stops),",
            "  or the --view window was closed; 1 the replay diverges;",
            "  2 the log cannot be read, or --view finds no display.",
            "",
            "Keys in the --view window: Space play/pause, \u2190/\u2192 one tick, Shift+\u2190/\u2192 5 s,",
            "  Home/End, +/- speed, PgUp/PgDn previous/next goal, T trails, F1 help."})
public final class ReplayMain implements Callable<Integer> {

    @Parameters(index = "0", paramLabel = "LOG", description = "match log written by smas sim --record (.gz: gzip)")
    private Path log;

    @Option(names = "--view", description = "watch the log in a window (needs a display) instead of verifying it")
    private boolean view;

    @Option(names = "--speed", paramLabel = "X", defaultValue = "1",
            description = "with --view: the starting speed, one of 0.25, 0.5, 1, 2, 4, 8, 16 (default: ${DEFAULT-VALUE})")
    private String speed;

    @Option(names = "--fcl-dir", paramLabel = "DIR",
            description = "fuzzy rule directory to verify with instead of the one named in the log")
    private Path fclDir;

    /** Logs above this size take seconds to read: say so. */
    private static final long LARGE_LOG_BYTES = 16L << 20;

    private final Supplier<Optional<ReplayWindow>> windows;

    /** Without a viewer: {@code --view} says where the viewer is ({@code smas-ui.jar}). */
    public ReplayMain() {
        this(Optional::empty);
    }

    /** With the viewer {@code --view} opens (the {@code ui} module's, or a test's). */
    public ReplayMain(Supplier<Optional<ReplayWindow>> windows) {
        this.windows = windows;
    }

    public static void main(String[] args) {
        System.exit(new CommandLine(new ReplayMain()).execute(args));
    }

    @Override
    public Integer call() throws Exception {
        if (!Files.isReadable(log)) {
            System.err.println("smas replay: cannot read " + log);
            return 2;
        }
        return view ? watch() : verify();
    }

    private int verify() throws IOException {
        ReplayReport report;
        try (MatchLogReader reader = MatchLogReader.open(log)) {
            report = new ReplayVerifier(new ProtocolCodec(), TeamRoster::of).verify(reader, fclDir);
        } catch (IllegalArgumentException e) {
            return fail(e.getMessage());
        } catch (IOException e) {
            return fail(unreadable(e));
        }
        System.out.println(report.describe());
        return report.matches() ? 0 : 1;
    }

    private int watch() throws InterruptedException {
        ReplaySpeed start;
        try {
            start = ReplaySpeed.parse(speed);
        } catch (IllegalArgumentException e) {
            System.err.println("smas replay: --speed: " + e.getMessage());
            return 2;
        }
        if (fclDir != null) {
            System.err.println("smas replay: --fcl-dir is for verifying; --view shows the log as recorded");
            return 2;
        }
        Optional<ReplayWindow> window = windows.get();
        if (window.isEmpty()) {
            System.err.println("smas replay: no replay viewer in this jar; --view needs smas-ui.jar "
                    + "(scripts/smas replay LOG --view)");
            return 2;
        }
        RecordedMatch match;
        try (MatchLogReader reader = MatchLogReader.open(log)) {
            // the header first: a file that is not a log fails before anything else
            String noDisplay = window.get().displayProblem();
            if (noDisplay != null) {
                System.err.println("smas replay: --view needs a display: " + noDisplay);
                return 2;
            }
            long size = Files.size(log);
            if (size > LARGE_LOG_BYTES) {
                System.err.printf(java.util.Locale.ROOT, "smas replay: reading %s (%d MB)…%n", log, size >> 20);
            }
            match = RecordedMatch.read(reader);
        } catch (IllegalArgumentException e) {
            return fail(e.getMessage());
        } catch (IOException e) {
            return fail(unreadable(e));
        }
        if (match.note() != null) {
            System.err.println("smas replay: " + log + ": " + match.note());
        }
        try {
            window.get().showAndWait(match, log, start);
        } catch (IllegalStateException e) {
            System.err.println("smas replay: " + e.getMessage());
            return 2;
        }
        return 0;
    }

    /** A broken file (e.g. a .gz that is not gzip, or cut in the middle of its compressed data), for a human. */
    private static String unreadable(IOException e) {
        return "cannot read it: " + (e.getMessage() == null ? e.getClass().getSimpleName() : e.getMessage());
    }

    private int fail(String why) {
        System.err.println("smas replay: " + log + ": " + why);
        return 2;
    }
}
