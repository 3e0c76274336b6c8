package org.smas.tests.launch;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import java.util.function.Consumer;

/**
 * One started process of a match. Its stdout and stderr go, merged and line by line, to its own log file
 * (and, when asked, to an echo such as the console with a name prefix).
 */
public final class ChildProcess {
    private final String name;
    private final List<String> command;
    private final Process process;
    private final Path log;
    private final Thread pump;

    private ChildProcess(String name, List<String> command, Process process, Path log, Consumer<String> echo)
            throws IOException {
        this.name = name;
        this.command = List.copyOf(command);
        this.process = process;
        this.log = log;
        Writer out = Files.newBufferedWriter(log, StandardCharsets.UTF_8);
        this.pump = new Thread(() -> pumpLines(out, echo), "log-" + name);
        pump.setDaemon(true);
        pump.start();
    }

    /** Starts {@code command} in {@code workDir}; its output goes to {@code log}; {@code echo} may be null. */
    public static ChildProcess start(String name, List<String> command, Path workDir, Path log, Consumer<String> echo)
            throws IOException {
        Files.createDirectories(log.toAbsolutePath().getParent());
        Process p = new ProcessBuilder(command)
                .directory(workDir.toFile())
                .redirectErrorStream(true)
                .redirectInput(ProcessBuilder.Redirect.from(nullDevice()))
                .start();
        return new ChildProcess(name, command, p, log, echo);
    }

    private static java.io.File nullDevice() {
        return new java.io.File(System.getProperty("os.name", "").startsWith("Windows") ? "NUL" : "/dev/null");
    }

    private void pumpLines(Writer out, Consumer<String> echo) {
        try (out; BufferedReader in = new BufferedReader(
                new InputStreamReader(process.getInputStream(), StandardCharsets.UTF_8))) {
            String line;
            while ((line = in.readLine()) != null) {
                out.write(line);
                out.write('\n');
                out.flush(); // a crash must leave the last lines in the file
                if (echo != null) {
                    echo.accept("[" + name + "] " + line);
                }
            }
        } catch (IOException e) {
            // the process went away; what was read is in the file
        }
    }

    public String name() {
        return name;
    }

    public List<String> command() {
        return command;
    }

    public Path log() {
        return log;
    }

    public long pid() {
        return process.pid();
    }

    public boolean isAlive() {
        return process.isAlive();
    }

    /** Exit code; only once the process has ended. */
    public int exitCode() {
        return process.exitValue();
    }

    public CompletableFuture<ChildProcess> onExit() {
        return process.onExit().thenApply(p -> this);
    }

    /** Waits for the process to end; true when it ended in time. The log is complete afterwards. */
    public boolean awaitExit(Duration timeout) throws InterruptedException {
        boolean ended = process.waitFor(timeout.toMillis(), TimeUnit.MILLISECONDS);
        if (ended) {
            pump.join(2000);
        }
        return ended;
    }

    /** Asks the process (and what it started) to stop, then kills it after {@code grace}. */
    public void stop(Duration grace) throws InterruptedException {
        if (!process.isAlive()) {
            pump.join(2000);
            return;
        }
        process.descendants().forEach(ProcessHandle::destroy);
        process.destroy();
        if (!awaitExit(grace)) {
            process.descendants().forEach(ProcessHandle::destroyForcibly);
            process.destroyForcibly();
            awaitExit(grace);
        }
    }

    /** Kills at once, without waiting; for shutdown hooks. */
    void kill() {
        process.descendants().forEach(ProcessHandle::destroyForcibly);
        process.destroyForcibly();
    }

    @Override
    public String toString() {
        return name + " (pid " + process.pid() + ")";
    }
}
