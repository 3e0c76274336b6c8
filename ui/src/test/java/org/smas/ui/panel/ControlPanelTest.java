package org.smas.ui.panel;

import static org.assertj.core.api.Assertions.assertThat;
import static org.awaitility.Awaitility.await;

import java.awt.GraphicsEnvironment;
import java.awt.Window;
import java.lang.reflect.InvocationTargetException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import java.util.concurrent.atomic.AtomicReference;
import javax.swing.AbstractButton;
import javax.swing.JDialog;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.Assumptions;
import org.smas.protocol.GameState;
import org.smas.sim.ClockMode;
import org.smas.sim.SimConfig;
import org.smas.sim.Simulator;
import org.smas.sim.WorldSnapshot;
import org.smas.sim.play.TeamKind;

/**
 * The control panel used as a person uses it (DESIGN.md §1 set-up order), with real processes: open the panel, press
 * Coach, start five RCS processes, wait until the side panel lists five connected robots, press Start, watch the
 * clock and the ball move, Pause (the clock stops), End (the summary shows). A screenshot of the window is saved
 * under {@code target/panel-screenshots/} at every step. Needs a display (Xvfb in CI).
 */
@Tag("system")
class ControlPanelTest {
    private static final Path SHOTS = Path.of("target", "panel-screenshots");

    private Simulator sim;
    private ControlPanel panel;
    private Thread match;
    private final List<Process> robots = new ArrayList<>();

    @BeforeEach
    void needsDisplay() {
        Assumptions.assumeFalse(GraphicsEnvironment.isHeadless(), "no display: the control panel test needs one (Xvfb)");
    }

    @Test
    void aPersonCoachesStartsPausesAndEndsAMatch() throws Exception {
        Path root = root();
        Path rcsJar = root.resolve("rcs/target/smas-rcs.jar");
        assertThat(rcsJar).as("the RCS jar (built by the rcs module before ui: mvn package)").exists();
        Files.createDirectories(SHOTS);
        Path log = SHOTS.resolve("match.log");
        SimConfig config = SimConfig.builder().headless(false)
                .game(new SimConfig.Game(7, 5, 25, ClockMode.REALTIME, TeamKind.REMOTE, TeamKind.DMOD, null)).anyLoopbackPorts()
                .outputs(log, null).waits(250, 100, -1).build();
        sim = Simulator.open(config);
        assertThat(sim.engine().settings().autoStart()).as("with a panel the match waits for Start").isFalse();
        panel = new ControlPanel(0);
        panel.open(sim, config);
        match = new Thread(sim::runToEnd, "test-match");
        match.start();
        PanelFrame f = panel.frame();

        // 1. opened: nothing connected, Start disabled and says why
        await().atMost(Duration.ofSeconds(5)).until(() -> onEdt(f::hintText).contains("Start the coach first"));
        assertThat(onEdt(() -> f.startButton().isEnabled())).isFalse();
        assertThat(onEdt(() -> f.startButton().getToolTipText())).contains("Start the coach first");
        assertThat(onEdt(() -> f.coachButton().isEnabled())).isTrue();
        assertThat(onEdt(() -> f.slots().connected())).isZero();
        assertThat(onEdt(f::clockText)).isEqualTo("0:00.0 / 5:00.0");
        // every command has its key in the Match menu, bound to the button's own action
        for (AbstractButton b : List.of(f.coachButton(), f.startButton(), f.pauseButton(), f.endButton())) {
            char key = onEdt(b::getText).charAt(0);
            javax.swing.JMenuItem item = onEdt(() -> menuItemFor(f, javax.swing.KeyStroke.getKeyStroke(key, 0)));
            assertThat(item).as("menu item with key " + key).isNotNull();
            assertThat(item.getAction()).isSameAs(b.getAction());
            assertThat(onEdt(b::getMnemonic)).isEqualTo((int) key);
        }
        shot(f, "1-opened");

        // 2. Coach: the coach runs in this process on a free port, the button is disabled
        click(f.coachButton());
        await().atMost(Duration.ofSeconds(10))
                .until(() -> onEdt(() -> f.coachLauncher().state()) == CoachLauncher.State.RUNNING);
        await().atMost(Duration.ofSeconds(2)).until(() -> !onEdt(() -> f.coachButton().isEnabled()));
        await().atMost(Duration.ofSeconds(2)).until(() -> onEdt(f::hintText).contains("0 of 5 robots connected"));
        int coachPort = f.coachLauncher().coach().port();
        assertThat(f.coachLauncher().coach().config().network().vision().port()).isEqualTo(sim.visionPort());
        assertThat(f.coachLauncher().coach().config().network().sim().port()).isEqualTo(sim.actionPort());
        shot(f, "2-coach-running");

        // 3. five real RCS processes connect; the side panel lists them
        for (int i = 0; i < 5; i++) {
            // small, quick-starting JVMs: five start at once next to the build
            robots.add(new ProcessBuilder(javaBin(), "-XX:TieredStopAtLevel=1", "-XX:+UseSerialGC", "-Xmx128m",
                    "-jar", rcsJar.toString(), "--coach", "127.0.0.1:" + coachPort,
                    "--bind", "127.0.0.1", "--name", "rcs" + (i + 1))
                    .redirectErrorStream(true).redirectOutput(SHOTS.resolve("rcs" + (i + 1) + ".out").toFile()).start());
        }
        await().atMost(Duration.ofSeconds(90)).pollInterval(Duration.ofMillis(200))
                .until(() -> onEdt(() -> f.slots().connected()) == 5);
        for (int row = 0; row < 5; row++) {
            int r = row;
            TeamSlot slot = onEdt(() -> f.slots().slot(r));
            assertThat(slot.robotId()).isEqualTo(6 + row);
            assertThat(slot.address()).contains("127.0.0.1:");
            assertThat(slot.role()).isNotEmpty();
        }
        await().atMost(Duration.ofSeconds(2)).until(() -> onEdt(() -> f.startButton().isEnabled()));
        assertThat(onEdt(f::hintText)).contains("press Start");
        assertThat(sim.engine().state()).isEqualTo(GameState.WAITING);
        shot(f, "3-five-connected");

        // 4. Start: the clock runs and the ball moves; every robot answers frames
        WorldSnapshot before = sim.engine().snapshot();
        click(f.startButton());
        await().atMost(Duration.ofSeconds(5)).until(() -> playedSeconds(onEdt(f::clockText)) >= 1.0);
        await().atMost(Duration.ofSeconds(20)).until(() -> {
            WorldSnapshot shown = onEdt(() -> f.field().shown());
            return Math.hypot(shown.ball().x() - before.ball().x(), shown.ball().y() - before.ball().y()) > 0.02;
        });
        await().atMost(Duration.ofSeconds(5)).until(() -> {
            for (int row = 0; row < 5; row++) {
                int r = row;
                if (onEdt(() -> f.slots().slot(r)).answered() == 0) {
                    return false;
                }
            }
            return true;
        });
        assertThat(onEdt(() -> f.pauseButton().isEnabled())).isTrue();
        assertThat(onEdt(() -> f.startButton().isEnabled())).isFalse();
        await().atMost(Duration.ofSeconds(10)).until(() -> playedSeconds(onEdt(f::clockText)) >= 4.0);
        // answers before kick-off and replaced ones are harmless: the slots' Refused column stays at 0
        for (int row = 0; row < 5; row++) {
            int r = row;
            assertThat(onEdt(() -> f.slots().getValueAt(r, SlotTableModel.REFUSED))).as("robot %d refused", 6 + row)
                    .isEqualTo(0L);
        }
        shot(f, "4-running");

        // resizing the window scales the field
        double fullScale = onEdt(() -> f.field().scale().pixelsPerUnit());
        java.awt.Dimension full = onEdt(f::getSize);
        onEdt(() -> {
            f.setSize(1000, 620);
            f.validate();
            return null;
        });
        double smallScale = onEdt(() -> f.field().scale().pixelsPerUnit());
        assertThat(smallScale).isLessThan(fullScale).isGreaterThan(0);
        shot(f, "4a-resized");
        onEdt(() -> {
            f.setSize(full);
            f.validate();
            return null;
        });

        // the fuzzy view marks the selected robot's live inputs
        onEdt(() -> {
            f.tabs().setSelectedComponent(f.fuzzy());
            return null;
        });
        await().atMost(Duration.ofSeconds(3)).until(() -> onEdt(() -> f.fuzzy().lastReading()) != null);
        assertThat(onEdt(() -> f.fuzzy().charts().keySet())).contains("avoid.distance", "avoid.angle", "avoid.turn",
                "avoid.speed", "pass.distance", "pass.angle", "pass.turn");
        shot(f, "4b-fuzzy");
        onEdt(() -> {
            f.tabs().setSelectedIndex(0);
            return null;
        });

        // 5. Pause: the clock stops
        click(f.pauseButton());
        await().atMost(Duration.ofSeconds(2)).until(() -> sim.engine().state() == GameState.PAUSED);
        await().atMost(Duration.ofSeconds(2)).until(() -> "Resume".equals(onEdt(() -> f.pauseButton().getText())));
        String paused = await().pollDelay(Duration.ofMillis(150)).atMost(Duration.ofSeconds(1))
                .until(() -> onEdt(f::clockText), java.util.Objects::nonNull);
        assertThat(playedSeconds(paused)).isGreaterThanOrEqualTo(1.0);
        await().during(Duration.ofMillis(600)).atMost(Duration.ofSeconds(2))
                .until(() -> onEdt(f::clockText).equals(paused));
        shot(f, "5-paused");

        // 6. End (confirmed in the dialog): the summary shows score, passes, response times and the log
        SwingUtilities.invokeLater(f.endButton()::doClick);
        AbstractButton confirm = await().atMost(Duration.ofSeconds(3)).until(() -> onEdt(() -> findButton("End match")),
                b -> b != null);
        click(confirm);
        await().atMost(Duration.ofSeconds(10)).until(() -> onEdt(f::summaryText) != null);
        String summary = onEdt(f::summaryText);
        assertThat(summary).contains("Score", "Passes", "Response time", "p99", log.toAbsolutePath().toString());
        WorldSnapshot last = sim.engine().snapshot();
        assertThat(summary).contains("west " + last.score().west() + " : " + last.score().east() + " east");
        assertThat(onEdt(() -> f.endButton().isEnabled())).isFalse();
        assertThat(onEdt(() -> f.pauseButton().isEnabled())).isFalse();
        shot(f, "6-ended");
        shotWindow(findDialog("summaryDialog"), "6b-summary");
    }

    @AfterEach
    void tearDown() throws Exception {
        for (Process p : robots) {
            p.destroy();
        }
        if (panel != null) {
            panel.close();
            await().atMost(Duration.ofSeconds(10)).until(panel::isClosed);
        }
        if (sim != null) {
            sim.close();
        }
        if (match != null) {
            match.join(5000);
        }
        for (Process p : robots) {
            if (!p.waitFor(5, java.util.concurrent.TimeUnit.SECONDS)) {
                p.destroyForcibly();
            }
        }
    }

    // ---- helpers ----

    static Path root() {
        String r = System.getProperty("smas.root");
        Path p = r != null ? Path.of(r) : Path.of("..");
        return p.toAbsolutePath().normalize();
    }

    /** Seconds played on a clock label "m:ss.t / m:ss.t". */
    private static double playedSeconds(String label) {
        String played = label.substring(0, label.indexOf(' '));
        int colon = played.indexOf(':');
        return Integer.parseInt(played.substring(0, colon)) * 60 + Double.parseDouble(played.substring(colon + 1));
    }

    static String javaBin() {
        return Path.of(System.getProperty("java.home"), "bin", "java").toString();
    }

    static <T> T onEdt(Callable<T> c) throws InterruptedException, InvocationTargetException {
        AtomicReference<T> out = new AtomicReference<>();
        AtomicReference<Exception> err = new AtomicReference<>();
        SwingUtilities.invokeAndWait(() -> {
            try {
                out.set(c.call());
            } catch (Exception e) {
                err.set(e);
            }
        });
        if (err.get() != null) {
            throw new InvocationTargetException(err.get());
        }
        return out.get();
    }

    static void click(AbstractButton b) throws Exception {
        onEdt(() -> {
            assertThat(b.isEnabled()).as(b.getText() + " is enabled").isTrue();
            b.doClick();
            return null;
        });
    }

    private static javax.swing.JMenuItem menuItemFor(PanelFrame f, javax.swing.KeyStroke key) {
        javax.swing.JMenuBar bar = f.getJMenuBar();
        for (int m = 0; m < bar.getMenuCount(); m++) {
            javax.swing.JMenu menu = bar.getMenu(m);
            for (int i = 0; i < menu.getItemCount(); i++) {
                javax.swing.JMenuItem item = menu.getItem(i);
                if (item != null && key.equals(item.getAccelerator())) {
                    return item;
                }
            }
        }
        return null;
    }

    private static AbstractButton findButton(String text) {
        for (Window w : Window.getWindows()) {
            if (w instanceof JDialog d && d.isShowing()) {
                AbstractButton b = findButton(d.getRootPane(), text);
                if (b != null) {
                    return b;
                }
            }
        }
        return null;
    }

    private static AbstractButton findButton(java.awt.Container c, String text) {
        for (java.awt.Component child : c.getComponents()) {
            if (child instanceof AbstractButton b && text.equals(b.getText())) {
                return b;
            }
            if (child instanceof java.awt.Container cc) {
                AbstractButton b = findButton(cc, text);
                if (b != null) {
                    return b;
                }
            }
        }
        return null;
    }

    private static Window findDialog(String name) throws Exception {
        return onEdt(() -> {
            for (Window w : Window.getWindows()) {
                if (name.equals(w.getName()) && w.isShowing()) {
                    return w;
                }
            }
            return null;
        });
    }

    private static void shot(PanelFrame f, String name) throws Exception {
        shotWindow(f, name);
    }

    /** Paints the window into an image and saves it as a PNG. */
    private static void shotWindow(Window w, String name) throws Exception {
        Screenshots.save(w, SHOTS.resolve(name + ".png"));
    }
}
