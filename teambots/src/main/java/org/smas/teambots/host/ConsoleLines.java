package org.smas.teambots.host;

import java.io.ByteArrayOutputStream;
import java.io.OutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.util.function.Consumer;

/** A team's console: what it prints, cut into lines for the match log. */
final class ConsoleLines extends OutputStream {
    private final Consumer<String> sink;
    private final ByteArrayOutputStream line = new ByteArrayOutputStream();

    private ConsoleLines(Consumer<String> sink) {
        this.sink = sink;
    }

    /** A print stream whose every line goes to {@code sink} (without the line end). */
    static PrintStream to(Consumer<String> sink) {
        return new PrintStream(new ConsoleLines(sink), true, StandardCharsets.UTF_8);
    }

    @Override
    public void write(int b) {
        if (b == '\n') {
            sink.accept(line.toString(StandardCharsets.UTF_8));
            line.reset();
        } else if (b != '\r') {
            line.write(b);
        }
    }
}
