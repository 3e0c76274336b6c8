package org.smas.ui;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.smas.sim.testing.LogFixtures;

/** The window-opening entry points in a JVM without a display, whatever display the build has. */
class NoDisplayTest {
    @TempDir
    Path dir;

    private record Ended(int code, String out, String err) {
    }

    private Ended runWithoutDisplay(Class<?> main, String... args) throws IOException, InterruptedException {
        List<String> cmd = new ArrayList<>(List.of(Path.of(System.getProperty("java.home"), "bin", "java").toString(),
                "-cp", System.getProperty("java.class.path"), main.getName()));
        cmd.addAll(List.of(args));
        ProcessBuilder pb = new ProcessBuilder(cmd);
        pb.environment().remove("DISPLAY");
        pb.environment().remove("WAYLAND_DISPLAY");
        pb.redirectOutput(dir.resolve("out.txt").toFile());
        pb.redirectError(dir.resolve("err.txt").toFile());
        Process p = pb.start();
        assertThat(p.waitFor(120, TimeUnit.SECONDS)).as("the process ends").isTrue();
        return new Ended(p.exitValue(), Files.readString(dir.resolve("out.txt")), Files.readString(dir.resolve("err.txt")));
    }

    @Test
    void theSimulatorFallsBackToHeadless() throws Exception {
        Ended r = runWithoutDisplay(SimApp.class, "--west", "baseline", "--east", "dmod", "--minutes", "0.05",
                "--clock", "lockstep", "--vision-port", "0", "--action-port", "0");
        assertThat(r.code()).as(r.err()).isZero();
        assertThat(r.err()).contains("smas sim: no control panel: DISPLAY is not set (no X display; try xvfb-run); "
                + "running headless").doesNotContain("smas-ui.jar");
        assertThat(r.out()).contains("final score");
    }

    @Test
    void theReplayViewerFailsInOneLine() throws Exception {
        Path log = LogFixtures.play(dir.resolve("m.log"), 6, 0.05).log();
        Ended r = runWithoutDisplay(ReplayApp.class, log.toString(), "--view");
        assertThat(r.code()).as(r.err()).isEqualTo(2);
        assertThat(r.err()).isEqualTo("smas replay: --view needs a display: DISPLAY is not set (no X display; try "
                + "xvfb-run)" + System.lineSeparator());
    }
}
