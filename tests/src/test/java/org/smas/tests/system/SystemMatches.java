package org.smas.tests.system;

import org.smas.match.launch.Installation;
import org.smas.match.launch.MatchConfig;
import org.smas.match.launch.MatchFailure;
import org.smas.match.launch.MatchLauncher;
import org.smas.match.launch.MatchResult;
import org.smas.match.logs.LogScanner;

import java.io.IOException;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import java.util.stream.Collectors;

import static org.assertj.core.api.Assertions.assertThat;

/** Plays real matches for the system tests and checks what every match must satisfy. */
final class SystemMatches {
    /** The jars under test: those of {@code smas.root}, which the build sets from {@code -Dsmas.jars.root}. */
    static final Installation INSTALL = Installation.locate();
    /** No process of a system test may print a WARN or ERROR line. */
    static final LogScanner SCANNER = LogScanner.strict();

    private SystemMatches() {
    }

    static MatchResult play(MatchConfig config) throws MatchFailure, IOException, InterruptedException {
        return new MatchLauncher(INSTALL, line -> { }).play(config);
    }

    /** Fails listing every unexpected WARN / ERROR line of any process. */
    static void assertCleanLogs(MatchResult r) throws IOException {
        List<Path> logs = new ArrayList<>();
        for (MatchResult.ProcessRecord p : r.processes()) {
            logs.add(p.log());
        }
        assertCleanLogs(logs);
    }

    static void assertCleanLogs(List<Path> logs) throws IOException {
        List<LogScanner.Finding> found = SCANNER.scanAll(logs);
        assertThat(found).as("unexpected WARN/ERROR lines:%n%s",
                found.stream().map(Object::toString).collect(Collectors.joining("\n"))).isEmpty();
    }

    /** Runs the replay tool on a match log; returns its exit code, its output in {@code out}. */
    static int replay(Path log, Path out) throws IOException, InterruptedException {
        List<String> cmd = List.of(INSTALL.java().toString(), "-Dsmas.root=" + INSTALL.root(), "-cp",
                INSTALL.jar("sim").toString(), "org.smas.sim.replay.ReplayMain", log.toString());
        return run(cmd, out, Duration.ofMinutes(2), "replay of " + log);
    }

    /**
     * Runs {@code cmd} with its output (stdout and stderr) in {@code out}; returns its exit code. A process not done
     * within {@code limit} is killed and fails the test as {@code what}.
     */
    static int run(List<String> cmd, Path out, Duration limit, String what) throws IOException, InterruptedException {
        Process p = new ProcessBuilder(cmd).redirectErrorStream(true).redirectOutput(out.toFile()).start();
        if (!p.waitFor(limit.toMillis(), TimeUnit.MILLISECONDS)) {
            p.destroyForcibly();
            throw new AssertionError(what + " did not finish in " + limit.toSeconds() + " s");
        }
        return p.exitValue();
    }
}
