package org.smas.sim.team;

import java.io.BufferedWriter;
import java.io.Closeable;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.function.Consumer;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * Where hosted teams' console lines go: a file of their own (a match's {@link HostedTeams#CONSOLE_LOG}, on either
 * engine), a caller's list ({@code smas teambots check}), or the simulator's log.
 */
final class TeamConsole implements Consumer<String>, Closeable {
    private static final Logger LOG = LoggerFactory.getLogger(HostedTeams.class);

    /** Null: the lines go to {@link #lines}. */
    private final BufferedWriter file;
    private final Consumer<String> lines;

    private TeamConsole(BufferedWriter file, Consumer<String> lines) {
        this.file = file;
        this.lines = lines;
    }

    /** The console handing each line to {@code lines}. */
    static TeamConsole to(Consumer<String> lines) {
        return new TeamConsole(null, lines);
    }

    /**
     * The console writing to {@code file} (created, or emptied), or to the simulator's log when {@code null}.
     *
     * @throws UncheckedIOException when the file cannot be written
     */
    static TeamConsole open(Path file) {
        if (file == null) {
            return to(line -> LOG.info("team console {}", line));
        }
        try {
            return new TeamConsole(Files.newBufferedWriter(file, StandardCharsets.UTF_8), null);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot write the teams' console to " + file, e);
        }
    }

    @Override
    public synchronized void accept(String line) {
        if (file == null) {
            lines.accept(line);
            return;
        }
        try {
            file.write(line);
            file.write('\n');
        } catch (IOException e) {
            throw new UncheckedIOException("cannot write the teams' console", e);
        }
    }

    @Override
    public synchronized void close() {
        if (file == null) {
            return;
        }
        try {
            file.close();
        } catch (IOException e) {
            throw new UncheckedIOException("cannot write the teams' console", e);
        }
    }
}
