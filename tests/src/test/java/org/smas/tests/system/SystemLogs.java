package org.smas.tests.system;

import org.junit.jupiter.api.TestInfo;
import org.junit.jupiter.api.extension.ExtensionContext;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Comparator;
import java.util.stream.Stream;

/**
 * {@code tests/target/system-logs/<class>/<test>/}: every process's log and the match log of one system test,
 * kept when the test fails ({@link KeepLogsOnFailure}).
 */
final class SystemLogs {
    private SystemLogs() {
    }

    static Path root() {
        String p = System.getProperty("smas.logs");
        return (p != null && !p.isBlank() ? Path.of(p) : Path.of("target", "system-logs")).toAbsolutePath();
    }

    static Path dirFor(ExtensionContext ctx) {
        return dir(ctx.getRequiredTestClass(), ctx.getRequiredTestMethod().getName(), ctx.getDisplayName());
    }

    static Path dirFor(TestInfo info) {
        return dir(info.getTestClass().orElseThrow(), info.getTestMethod().orElseThrow().getName(),
                info.getDisplayName());
    }

    private static Path dir(Class<?> cls, String method, String display) {
        String name = display.startsWith(method) ? method : method + "-" + display;
        return root().resolve(cls.getSimpleName()).resolve(name.replaceAll("[^A-Za-z0-9._-]+", "_"));
    }

    /** A fresh (emptied) directory for this test. */
    static Path fresh(TestInfo info) throws IOException {
        Path dir = dirFor(info);
        delete(dir);
        Files.createDirectories(dir);
        return dir;
    }

    static void delete(Path dir) throws IOException {
        if (!Files.exists(dir)) {
            return;
        }
        try (Stream<Path> s = Files.walk(dir)) {
            for (Path p : s.sorted(Comparator.reverseOrder()).toList()) {
                Files.delete(p);
            }
        }
    }
}
