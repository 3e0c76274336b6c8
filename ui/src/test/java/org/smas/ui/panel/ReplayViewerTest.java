package org.smas.ui.panel;

import static org.assertj.core.api.Assertions.assertThat;
import static org.awaitility.Awaitility.await;
import static org.smas.ui.panel.ControlPanelTest.onEdt;

import java.awt.GraphicsEnvironment;
import java.awt.event.InputEvent;
import java.awt.event.KeyEvent;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import javax.swing.JComponent;
import javax.swing.SwingUtilities;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.smas.protocol.Side;
import org.smas.sim.play.Goal;
import org.smas.sim.replay.RecordedMatch;
import org.smas.sim.replay.ReplaySpeed;
import org.smas.sim.testing.LogFixtures;

/**
 * The replay window used as a person uses it, on a log recorded by playing a real match headless: open it,
 * press Play and watch the clock run, pause, step, skip, change speed, jump to a goal and to the end (the
 * log's final score shows). Screenshots under {@code target/replay-screenshots/}. Needs a display (Xvfb).
 */
@Tag("system")
class ReplayViewerTest {
    private static final Path SHOTS = Path.of("target", "replay-screenshots");
    /** Seed 268 plays 2-0 in one minute, the second goal three ticks before the end. */
    private static final long SEED = 268;

    private static Path log;
    private static List<Goal> goals;
    private ReplayViewer viewer;

    @BeforeAll
    static void recordAMatch() throws IOException {
        Files.createDirectories(SHOTS);
        LogFixtures.Played played = LogFixtures.play(SHOTS.resolve("replay-seed268.log"), SEED, 1);
        log = played.log();
        goals = played.engine().match().goals();
    }

    @BeforeEach
    void needsDisplay() {
        Assumptions.assumeFalse(GraphicsEnvironment.isHeadless(), "no display: the replay window test needs one (Xvfb)");
    }

    @AfterEach
    void close() {
        if (viewer != null) {
            viewer.close();
            await().atMost(Duration.ofSeconds(5)).until(viewer::isClosed);
        }
    }

    @Test
    void aPersonPlaysPausesStepsSeeksAndSeesTheFinalScore() throws Exception {
        RecordedMatch match = RecordedMatch.load(log);
        String endLine = Files.readString(log).lines().reduce((a, b) -> b).orElseThrow();
        assertThat(endLine).isEqualTo("# end ticks=2400 score=2-0");
        assertThat(goals).hasSize(2);
        viewer = new ReplayViewer();
        assertThat(viewer.displayProblem()).isNull();
        viewer.open(match, log, ReplaySpeed.NORMAL);
        ReplayFrame f = viewer.frame();

        // opened at kick-off, paused; the title names the file, the seed and the teams
        assertThat(onEdt(f::getTitle)).contains("replay-seed268.log", "seed 268", "baseline vs dmod");
        assertThat(onEdt(f::clockText)).isEqualTo("0:00.0 / 1:00.0");
        assertThat(onEdt(f::tickText)).isEqualTo("tick 0 / 2400");
        assertThat(onEdt(f::scoreText)).isEqualTo("West 0 : 0 East");
        assertThat(onEdt(f::stateText)).isEqualTo("paused");
        assertThat(onEdt(() -> f.slider().getMaximum())).isEqualTo(2400);
        assertThat(onEdt(() -> f.slider().goals())).isEqualTo(goals);
        int x0 = onEdt(() -> f.slider().xOf(0));
        int xGoal = onEdt(() -> f.slider().xOf(goals.get(0).tick()));
        int xEnd = onEdt(() -> f.slider().xOf(2400));
        assertThat(xGoal).isStrictlyBetween(x0, xEnd);
        assertThat(onEdt(() -> f.slider().goalAt(xGoal))).isZero();
        assertThat(onEdt(() -> f.slider().goalAt(x0))).isEqualTo(-1);
        assertThat(onEdt(f::timerRunning)).isFalse();
        shot(f, "1-opened");

        // Play: the clock runs
        click(f);
        await().atMost(Duration.ofSeconds(10)).until(() -> played(onEdt(f::clockText)) >= 1.0);
        assertThat(onEdt(f::stateText)).isEqualTo("playing ×1");
        assertThat(onEdt(() -> f.playButton().getText())).isEqualTo("Pause");
        assertThat(onEdt(() -> f.field().shown().time().tick())).isPositive();
        shot(f, "2-playing");

        // Space pauses: the clock stops
        press(f, KeyEvent.VK_SPACE, 0);
        assertThat(onEdt(f::stateText)).isEqualTo("paused");
        String paused = onEdt(f::clockText);
        await().during(Duration.ofMillis(300)).atMost(Duration.ofSeconds(2)).until(() -> onEdt(f::clockText).equals(paused));
        long at = onEdt(() -> f.player().tick());
        assertThat(onEdt(f::tickText)).isEqualTo("tick " + at + " / 2400");

        // → one tick, Shift+→ five seconds, ← back, Home to the kick-off
        press(f, KeyEvent.VK_RIGHT, 0);
        assertThat(onEdt(() -> f.player().tick())).isEqualTo(at + 1);
        press(f, KeyEvent.VK_RIGHT, InputEvent.SHIFT_DOWN_MASK);
        assertThat(onEdt(() -> f.player().tick())).isEqualTo(at + 201);
        press(f, KeyEvent.VK_LEFT, 0);
        assertThat(onEdt(() -> f.player().tick())).isEqualTo(at + 200);
        assertThat(onEdt(() -> f.field().shown().time().tick())).isEqualTo(at + 200);
        assertThat(onEdt(() -> f.slider().getValue())).isEqualTo((int) (at + 200));
        press(f, KeyEvent.VK_HOME, 0);
        assertThat(onEdt(f::clockText)).isEqualTo("0:00.0 / 1:00.0");

        // + and − change the speed, shown in the selector
        press(f, KeyEvent.VK_EQUALS, InputEvent.SHIFT_DOWN_MASK);
        press(f, KeyEvent.VK_ADD, 0);
        assertThat(onEdt(() -> f.speeds().getSelectedItem())).isEqualTo(ReplaySpeed.X4);
        press(f, KeyEvent.VK_MINUS, 0);
        assertThat(onEdt(() -> f.player().speed())).isEqualTo(ReplaySpeed.DOUBLE);
        onEdt(() -> {
            f.speeds().setSelectedItem(ReplaySpeed.X16);
            return null;
        });
        assertThat(onEdt(() -> f.player().speed())).isEqualTo(ReplaySpeed.X16);

        // PgDn: shortly before the first goal; playing through it puts it on the scoreboard
        press(f, KeyEvent.VK_PAGE_DOWN, 0);
        long lead = goals.get(0).tick() - 120;
        assertThat(onEdt(() -> f.player().tick())).isEqualTo(lead);
        assertThat(onEdt(f::scoreText)).isEqualTo("West 0 : 0 East");
        press(f, KeyEvent.VK_MINUS, 0);
        press(f, KeyEvent.VK_SUBTRACT, 0);
        assertThat(onEdt(() -> f.player().speed())).isEqualTo(ReplaySpeed.X4);
        click(f);
        await().atMost(Duration.ofSeconds(10)).until(() -> onEdt(() -> f.player().tick()) > goals.get(0).tick() + 40);
        press(f, KeyEvent.VK_SPACE, 0);
        assertThat(onEdt(() -> f.player().tick())).isLessThan(goals.get(1).tick());
        assertThat(onEdt(f::scoreText)).isEqualTo("West 1 : 0 East");

        // the slider seeks (as a drag does)
        onEdt(() -> {
            f.slider().setValue(1200);
            return null;
        });
        assertThat(onEdt(f::clockText)).isEqualTo("0:30.0 / 1:00.0");
        assertThat(onEdt(() -> f.field().shown().time().tick())).isEqualTo(1200);
        // after a jump the trails show the ticks before it at once (no goal nearby cuts them)
        assertThat(onEdt(() -> f.field().trailSamples(0))).isEqualTo(Trails.LENGTH);
        assertThat(onEdt(() -> f.field().trailSamples(10))).isEqualTo(Trails.LENGTH);
        press(f, KeyEvent.VK_LEFT, 0);
        assertThat(onEdt(() -> f.field().trailSamples(0))).isEqualTo(Trails.LENGTH);
        press(f, KeyEvent.VK_HOME, 0);
        assertThat(onEdt(() -> f.field().trailSamples(0))).isEqualTo(1);
        press(f, KeyEvent.VK_RIGHT, 0);
        press(f, KeyEvent.VK_RIGHT, 0);
        assertThat(onEdt(() -> f.field().trailSamples(0))).isEqualTo(3);

        // a click on the track jumps there; the tooltip names the goal under the mouse
        int x1800 = onEdt(() -> f.slider().xOf(1800));
        int y = onEdt(() -> f.slider().getHeight() / 2 + 3);
        mouse(f.slider(), java.awt.event.MouseEvent.MOUSE_PRESSED, x1800, y);
        mouse(f.slider(), java.awt.event.MouseEvent.MOUSE_RELEASED, x1800, y);
        long perPixel = 2400 / Math.max(1, xEnd - x0) + 1;
        assertThat(onEdt(() -> f.player().tick())).isBetween(1800 - perPixel, 1800 + perPixel);
        assertThat(onEdt(() -> f.slider().getValueIsAdjusting())).isFalse();
        assertThat(onEdt(() -> f.field().shown().time().tick())).isEqualTo(onEdt(() -> f.player().tick()));
        String tip = onEdt(() -> f.slider().getToolTipText(new java.awt.event.MouseEvent(f.slider(),
                java.awt.event.MouseEvent.MOUSE_MOVED, 0, 0, xGoal, y, 0, false)));
        assertThat(tip).isEqualTo("0:13.8 west scores: 1-0 (tick " + goals.get(0).tick() + ")");

        // a moment with the robots around the ball, for the screenshot
        onEdt(() -> {
            f.speeds().setSelectedItem(ReplaySpeed.NORMAL);
            f.slider().setValue((int) goals.get(0).tick() - 20);
            return null;
        });
        shot(f, "3-before-goal");

        // End: the log's final score, the last tick
        press(f, KeyEvent.VK_END, 0);
        assertThat(onEdt(f::scoreText)).isEqualTo("West 2 : 0 East");
        assertThat(onEdt(f::tickText)).isEqualTo("tick 2400 / 2400");
        assertThat(onEdt(f::clockText)).isEqualTo("1:00.0 / 1:00.0");
        assertThat(onEdt(f::stateText)).isEqualTo("end of match");
        assertThat(onEdt(() -> f.field().shown().score().west())).isEqualTo(2);
        shot(f, "4-end");

        // Play at the end starts over
        click(f);
        assertThat(onEdt(() -> f.player().tick())).isLessThan(100);
        press(f, KeyEvent.VK_SPACE, 0);
    }

    @Test
    void aCutOffLogOpensUpToWhereItStopsWithANote() throws Exception {
        String text = Files.readString(log);
        Path cut = SHOTS.resolve("replay-cut.log");
        Files.writeString(cut, text.substring(0, text.length() * 3 / 5));
        RecordedMatch match = RecordedMatch.load(cut);
        viewer = new ReplayViewer();
        viewer.open(match, cut, ReplaySpeed.X8);
        ReplayFrame f = viewer.frame();
        assertThat(onEdt(f::getTitle)).contains("replay-cut.log", "cut off");
        assertThat(onEdt(f::noteText)).startsWith("The log stops at tick " + match.lastTick()).contains("without its end line");
        assertThat(onEdt(() -> f.speeds().getSelectedItem())).isEqualTo(ReplaySpeed.X8);
        press(f, KeyEvent.VK_END, 0);
        assertThat(onEdt(f::tickText)).isEqualTo("tick " + match.lastTick() + " / " + match.lastTick());
        assertThat(onEdt(f::stateText)).isEqualTo("end of log");
        // the score as of the log's last tick
        assertThat(onEdt(f::scoreText)).isEqualTo("West " + match.scoreWest(match.lastTick()) + " : "
                + match.scoreEast(match.lastTick()) + " East");
        shot(f, "5-cut-off");
    }

    // ---- helpers ----

    private static void click(ReplayFrame f) throws Exception {
        onEdt(() -> {
            f.playButton().doClick();
            return null;
        });
    }

    /**
     * A key press as the window's key bindings receive it: every control leaves the focus alone, so a key goes
     * to the window itself, whose bindings Swing then looks up (WHEN_IN_FOCUSED_WINDOW, menu accelerators).
     */
    private static void press(ReplayFrame f, int key, int modifiers) throws Exception {
        boolean handled = onEdt(() -> SwingUtilities.processKeyBindings(new KeyEvent(f, KeyEvent.KEY_PRESSED,
                System.currentTimeMillis(), modifiers, key, KeyEvent.CHAR_UNDEFINED)));
        assertThat(handled).as("key " + KeyEvent.getKeyText(key) + " is bound").isTrue();
    }

    private static void mouse(javax.swing.JComponent c, int id, int x, int y) throws Exception {
        onEdt(() -> {
            c.dispatchEvent(new java.awt.event.MouseEvent(c, id, System.currentTimeMillis(),
                    InputEvent.BUTTON1_DOWN_MASK, x, y, 1, false, java.awt.event.MouseEvent.BUTTON1));
            return null;
        });
    }

    @Test
    void theViewerDrawsTheRecordedPassOrderAndSupportSpot() throws Exception {
        Path coached = SHOTS.resolve("replay-coached.log");
        org.smas.sim.testing.LogFixtures.playCoached(coached);
        RecordedMatch match = RecordedMatch.load(coached);
        viewer = new ReplayViewer();
        viewer.open(match, coached, ReplaySpeed.NORMAL);
        ReplayFrame f = viewer.frame();
        long during = org.smas.sim.testing.LogFixtures.PASS_ORDERED + 20;
        onEdt(() -> {
            f.slider().setValue((int) during);
            return null;
        });
        await().atMost(Duration.ofSeconds(5)).until(() -> onEdt(() -> f.field().shown().time().tick()) == during);
        var plan = onEdt(() -> f.field().shown().plan());
        assertThat(plan.pass()).isNotNull();
        assertThat(plan.pass().passer()).isEqualTo(9);
        assertThat(plan.pass().receiver()).isEqualTo(7);
        assertThat(plan.spots()).hasSize(1);
        shot(f, "5-pass-order");
        // the arrow is drawn in the plan's colour somewhere between passer and receiver
        assertThat(pixelsOf(f, org.smas.ui.panel.PlanLayer.PASS)).isPositive();
        onEdt(() -> {
            f.slider().setValue((int) org.smas.sim.testing.LogFixtures.PASS_ENDED + 5);
            return null;
        });
        await().atMost(Duration.ofSeconds(5)).until(() -> onEdt(() -> f.field().shown().plan().isEmpty()));
        assertThat(pixelsOf(f, org.smas.ui.panel.PlanLayer.PASS)).isZero();
    }

    /** Pixels of the field view painted exactly in {@code c} (alpha blended over the grass: compared opaque). */
    private static long pixelsOf(ReplayFrame f, java.awt.Color c) throws Exception {
        BufferedImage img = Screenshots.paint(f.field());
        // the colour over grass: blend as the layer does
        java.awt.Color grass = FieldView.GRASS;
        double a = c.getAlpha() / 255.0;
        int r = (int) Math.round(c.getRed() * a + grass.getRed() * (1 - a));
        int gg = (int) Math.round(c.getGreen() * a + grass.getGreen() * (1 - a));
        int b = (int) Math.round(c.getBlue() * a + grass.getBlue() * (1 - a));
        long n = 0;
        for (int y = 0; y < img.getHeight(); y++) {
            for (int x = 0; x < img.getWidth(); x++) {
                int p = img.getRGB(x, y);
                if (Math.abs(((p >> 16) & 0xff) - r) <= 3 && Math.abs(((p >> 8) & 0xff) - gg) <= 3
                        && Math.abs((p & 0xff) - b) <= 3) {
                    n++;
                }
            }
        }
        return n;
    }

    /** Seconds played on a clock label "m:ss.t / m:ss.t". */
    private static double played(String label) {
        String p = label.substring(0, label.indexOf(' '));
        int colon = p.indexOf(':');
        return Integer.parseInt(p.substring(0, colon)) * 60 + Double.parseDouble(p.substring(colon + 1));
    }

    private static void shot(ReplayFrame f, String name) throws Exception {
        Screenshots.save(f, SHOTS.resolve(name + ".png"));
    }
}
