package org.smas.ui.panel;

import static org.assertj.core.api.Assertions.assertThat;
import static org.awaitility.Awaitility.await;
import static org.smas.ui.panel.ControlPanelTest.click;
import static org.smas.ui.panel.ControlPanelTest.onEdt;

import java.awt.GraphicsEnvironment;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermission;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.smas.auth.TeamSecret;
import org.smas.sim.SimMain;
import picocli.CommandLine;

/**
 * {@code smas sim} with its panel is secure by default: without a secret option the simulator starts with a fresh
 * random secret in a key file only the user can read, the panel shows its path, and the Coach button's coach holds
 * it: a robot started with {@code smas rcs --secret-file PATH} wins a permit and the simulator takes its signed
 * actions, a robot without the key is refused. {@code --no-secret} plays unauthenticated. Needs a display (Xvfb in CI).
 */
@Tag("system")
class PanelSecretTest {
    private static final String HOST = "127.0.0.1";

    private final ControlPanel panel = new ControlPanel(0);
    private static final Path OUT = Path.of("target", "panel-secret");
    private final List<Process> robots = new ArrayList<>();
    private CompletableFuture<Integer> sim;

    @BeforeEach
    void needsDisplay() {
        Assumptions.assumeFalse(GraphicsEnvironment.isHeadless(), "no display: the control panel test needs one (Xvfb)");
    }

    @AfterEach
    void stop() throws Exception {
        robots.forEach(Process::destroy);
        panel.close();
        if (sim != null) {
            assertThat(sim.get(30, TimeUnit.SECONDS)).as("smas sim's exit code").isZero();
        }
    }

    @Test
    void withoutASecretOptionTheCoachButtonsCoachHoldsAFreshSecretOnlyTheUserCanRead() throws Exception {
        PanelFrame f = openPanel();
        Path key = f.setup().keyFile();
        assertThat(key).as("a fresh key file").isNotNull().exists();
        assertThat(Files.getPosixFilePermissions(key)).containsExactlyInAnyOrder(PosixFilePermission.OWNER_READ,
                PosixFilePermission.OWNER_WRITE);
        assertThat(Files.getPosixFilePermissions(key.getParent())).doesNotContain(PosixFilePermission.GROUP_READ,
                PosixFilePermission.OTHERS_READ, PosixFilePermission.GROUP_EXECUTE, PosixFilePermission.OTHERS_EXECUTE);
        assertThat(Files.readString(key).strip()).matches("[0-9a-f]{64}");
        assertThat(onEdt(f::teamKeyText)).contains(key.toString()).contains("--secret-file");

        int coachPort = startCoach(f);
        assertThat(f.coachLauncher().coach().config().permits().secret()).isEqualTo(TeamSecret.fromFile(key).text());
        assertThat(onEdt(f::stepsText)).contains("--secret-file " + key);

        robot(coachPort, "--secret-file", key.toString());
        await().atMost(Duration.ofSeconds(90)).until(() -> onEdt(() -> f.slots().connected()) == 1);
        // the robot takes the simulator's signed frames, and the simulator its actions, signed under the same secret
        await().atMost(Duration.ofSeconds(20)).until(() -> onEdt(() -> f.slots().slot(0)).answered() > 0);

        Process stranger = robot(coachPort);
        assertThat(stranger.waitFor(90, TimeUnit.SECONDS)).as("the stranger gave up").isTrue();
        assertThat(stranger.exitValue()).as("refused: no secret (exit 2)").isEqualTo(2);
        assertThat(onEdt(() -> f.slots().connected())).isEqualTo(1);
        Screenshots.save(f, OUT.resolve("keyed.png"));
    }

    @Test
    void noSecretPlaysUnauthenticated() throws Exception {
        PanelFrame f = openPanel("--no-secret");
        assertThat(f.setup().keyFile()).isNull();
        assertThat(onEdt(f::teamKeyText)).contains("unauthenticated");
        int coachPort = startCoach(f);
        assertThat(f.coachLauncher().coach().config().permits().secret()).isNull();
        assertThat(onEdt(f::stepsText)).doesNotContain("--secret-file");
        robot(coachPort);
        await().atMost(Duration.ofSeconds(90)).until(() -> onEdt(() -> f.slots().connected()) == 1);
    }

    /** {@code smas sim} on free loopback ports, its panel handed in, on a thread of its own until the panel closes. */
    private PanelFrame openPanel(String... extra) {
        List<String> args = new ArrayList<>(List.of("--bind", HOST, "--vision-port", "0", "--action-port", "0",
                "--minutes", "1"));
        args.addAll(List.of(extra));
        sim = CompletableFuture.supplyAsync(() -> new CommandLine(new SimMain(() -> Optional.of(panel)))
                .execute(args.toArray(String[]::new)));
        await().atMost(Duration.ofSeconds(20)).until(() -> panel.frame() != null || sim.isDone());
        assertThat(panel.frame()).as("the panel opened").isNotNull();
        return panel.frame();
    }

    private static int startCoach(PanelFrame f) throws Exception {
        click(f.coachButton());
        await().atMost(Duration.ofSeconds(10))
                .until(() -> onEdt(() -> f.coachLauncher().state()) == CoachLauncher.State.RUNNING);
        return f.coachLauncher().coach().port();
    }

    /** A robot control system process ({@code smas rcs}) on the panel's coach. */
    private Process robot(int coachPort, String... extra) throws Exception {
        Path jar = ControlPanelTest.root().resolve("rcs/target/smas-rcs.jar");
        assertThat(jar).as("the RCS jar (built by the rcs module before ui: mvn package)").exists();
        Files.createDirectories(OUT);
        List<String> cmd = new ArrayList<>(List.of(ControlPanelTest.javaBin(), "-XX:TieredStopAtLevel=1",
                "-XX:+UseSerialGC", "-Xmx128m", "-jar", jar.toString(), "--coach", HOST + ":" + coachPort, "--bind",
                HOST, "--name", "rcs" + robots.size()));
        cmd.addAll(List.of(extra));
        Process p = new ProcessBuilder(cmd).redirectErrorStream(true)
                .redirectOutput(OUT.resolve("rcs" + robots.size() + ".out").toFile()).start();
        robots.add(p);
        return p;
    }
}
