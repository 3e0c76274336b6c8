package org.smas.sim.record;

import java.io.Closeable;
import java.io.IOException;
import java.io.InputStream;
import java.io.InputStreamReader;
import java.io.Reader;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.zip.GZIPInputStream;

/**
 * Reads a match log written by {@link MatchRecorder}: the header, then one {@link TickLines} per tick (frame
 * line and action lines), until the end line or the end of the file. A cut-off tail (a last line without
 * terminator, or a tick missing actions) ends the reading as truncated instead of failing.
 */
public final class MatchLogReader implements Closeable {

    /**
     * The lines recorded for one tick: the frame, the robots' actions, then the coach's instruction copies taken
     * at that tick ({@code CH 2}; none in logs of matches without them, and in logs written before they were
     * recorded), then the display strings that changed at it ({@link DisplayLine}; none without TeamBots teams).
     */
    public record TickLines(String frame, List<String> actions, List<String> instructions, List<String> displays) {
        public TickLines(String frame, List<String> actions, List<String> instructions) {
            this(frame, actions, instructions, List.of());
        }

        public TickLines(String frame, List<String> actions) {
            this(frame, actions, List.of());
        }
    }

    /** How an instruction copy's line starts (a frame line starts {@code CH 1}). */
    private static final String INSTRUCTION_PREFIX = "CH 2;";

    private final Reader reader;
    private final LineSource lines;
    private final LogHeader header;
    private String pending;
    private boolean truncated;
    private String endLine;

    public MatchLogReader(Reader reader) throws IOException {
        this.reader = reader;
        this.lines = new LineSource(reader);
        String magic = lines.next();
        if (magic == null || !magic.equals(LogHeader.MAGIC)) {
            throw new IllegalArgumentException("not a smas match log (first line must be '" + LogHeader.MAGIC + "')");
        }
        Map<String, String> fields = new LinkedHashMap<>();
        String line;
        while ((line = lines.next()) != null && line.startsWith("#") && !line.startsWith(LogHeader.END_PREFIX)) {
            if (!lines.lastTerminated()) {
                throw new IllegalArgumentException("match log header is cut off");
            }
            String body = line.substring(1).trim();
            int eq = body.indexOf('=');
            if (eq > 0) {
                fields.put(body.substring(0, eq).trim(), body.substring(eq + 1).trim());
            }
        }
        this.header = LogHeader.parse(fields);
        this.pending = line;
        checkCut();
    }

    public static MatchLogReader open(Path file) throws IOException {
        InputStream raw = Files.newInputStream(file);
        if (file.getFileName().toString().endsWith(".gz")) {
            try {
                raw = new GZIPInputStream(raw, 1 << 16);
            } catch (java.util.zip.ZipException | java.io.EOFException e) {
                raw.close();
                throw new IOException("its name ends in .gz but it is not gzip data (" + e.getMessage() + ")", e);
            }
        }
        return new MatchLogReader(new InputStreamReader(raw, StandardCharsets.UTF_8));
    }

    public LogHeader header() {
        return header;
    }

    /**
     * The next tick's lines, or {@code null} at the end line or the end of the file ({@link #truncated()} then
     * tells which). {@code robots} action lines are expected after each frame line.
     */
    public TickLines next(int robots) throws IOException {
        if (truncated || endLine != null || pending == null) {
            if (pending == null && endLine == null) {
                truncated = true;
            }
            return null;
        }
        if (pending.startsWith(LogHeader.END_PREFIX)) {
            endLine = pending;
            return null;
        }
        String frame = pending;
        List<String> actions = new ArrayList<>(robots);
        for (int i = 0; i < robots; i++) {
            String a = lines.next();
            if (a == null || !lines.lastTerminated()) {
                truncated = true;
                return null;
            }
            if (a.startsWith("#")) {
                // a frame without its actions is the final frame: hand it back with no actions
                pending = a;
                return new TickLines(frame, List.copyOf(actions));
            }
            actions.add(a);
        }
        pending = lines.next();
        checkCut();
        List<String> instructions = linesStarting(INSTRUCTION_PREFIX);
        List<String> displays = linesStarting(DisplayLine.PREFIX);
        return new TickLines(frame, actions, instructions, displays);
    }

    /** The run of lines from the pending one on that start with {@code prefix}. */
    private List<String> linesStarting(String prefix) throws IOException {
        List<String> run = List.of();
        while (pending != null && pending.startsWith(prefix)) {
            if (run.isEmpty()) {
                run = new ArrayList<>(1);
            }
            run.add(pending);
            pending = lines.next();
            checkCut();
        }
        return run;
    }

    private void checkCut() {
        if (pending != null && !lines.lastTerminated()) {
            pending = null;
            truncated = true;
        }
    }

    /** Whether the log stopped before its end line. */
    public boolean truncated() {
        return truncated;
    }

    /** The end line, once reached, or {@code null}. */
    public String endLine() {
        return endLine;
    }

    @Override
    public void close() throws IOException {
        reader.close();
    }
}
