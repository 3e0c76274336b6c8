package org.smas.ui.panel;

import static org.assertj.core.api.Assertions.assertThat;
import static org.awaitility.Awaitility.await;
import static org.smas.ui.panel.ControlPanelTest.onEdt;

import java.awt.GraphicsEnvironment;
import java.nio.file.Path;
import java.time.Duration;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.Side;
import org.smas.sim.ClockMode;
import org.smas.sim.MatchEngine;
import org.smas.sim.RobotView;
import org.smas.sim.SimConfig;
import org.smas.sim.WorldSnapshot;
import org.smas.sim.play.TeamKind;
import org.smas.sim.replay.RecordedMatch;
import org.smas.sim.replay.ReplaySpeed;
import org.smas.sim.team.HostedTeams;
import org.smas.sim.team.TeamRoster;
import org.smas.teambots.host.TeamBotsMatch;
import org.smas.teambots.host.TeamBotsTeam;
import org.smas.teambots.load.TeamPath;

/**
 * TeamBots teams' {@code setDisplayString} labels drawn under their robots: live in the control panel (our own API
 * teams ManMarking west and PackedDefence east, hosted by the engine) and in the replay window of a recorded match.
 * Screenshots go to {@code target/teambots-screenshots/} ({@code docs/panel-teambots.png} is {@code panel.png}).
 * Needs a display (Xvfb in CI).
 */
@Tag("system")
class DisplayStringsViewTest {
    private static final Path SHOTS = Path.of("target", "teambots-screenshots");
    private static final String MAN_MARKING = "smasteams.ManMarking";
    private static final String PACKED_DEFENCE = "smasteams.PackedDefence";

    private ControlPanel panel;
    private MatchEngine engine;
    private ReplayViewer viewer;

    @BeforeEach
    void needsDisplay() {
        Assumptions.assumeFalse(GraphicsEnvironment.isHeadless(), "no display: the window tests need one (Xvfb)");
    }

    @AfterEach
    void close() {
        if (engine != null) {
            engine.end();
        }
        if (panel != null) {
            panel.close();
            await().atMost(Duration.ofSeconds(5)).until(panel::isClosed);
        }
        if (viewer != null) {
            viewer.close();
            await().atMost(Duration.ofSeconds(5)).until(viewer::isClosed);
        }
    }

    @Test
    void thePanelDrawsEachTeamsLabelsUnderItsRobots() throws Exception {
        SimConfig config = SimConfig.builder().headless(false)
                .game(new SimConfig.Game(3, 1, 25, ClockMode.REALTIME, TeamKind.REMOTE, TeamKind.REMOTE, null))
                .anyLoopbackPorts().waits(250, 100, -1).build();
        var settings = config.engineSettings();
        engine = new MatchEngine(settings, HostedTeams.of("teambots:" + MAN_MARKING, "teambots:" + PACKED_DEFENCE,
                team(MAN_MARKING).path().spec(), line -> { }).over(settings.setup(), TeamRoster.of(settings.setup(), null)));
        assertThat(PanelSetup.of(engine, config, 0).robotsNeeded()).as("hosted sides wait for no robots").isZero();
        assertThat(PanelSetup.of(new MatchEngine(settings, TeamRoster.of(settings.setup(), null)), config, 0)
                .robotsNeeded()).as("a remote side waits for its five").isEqualTo(ObjectIds.TEAM_SIZE);
        panel = new ControlPanel(0);
        panel.open(engine, config);
        Thread match = new Thread(engine::run, "test-match");
        match.setDaemon(true);
        match.start();
        PanelFrame f = panel.frame();
        engine.start(); // both sides are hosted here: no coach, no robots to wait for
        await().atMost(Duration.ofSeconds(30)).until(() -> engine.snapshot().simulatedSeconds() >= 4);
        engine.pause();
        long at = engine.snapshot().time().tick();
        await().atMost(Duration.ofSeconds(5)).until(() -> onEdt(() -> f.field().shown()).time().tick() == at);
        WorldSnapshot shown = onEdt(() -> f.field().shown());
        assertLabelled(shown, Side.WEST, "keeper", "ball", "marks ");
        assertLabelled(shown, Side.EAST, "challenge", "pack");
        Screenshots.save(f, SHOTS.resolve("panel.png"));
    }

    @Test
    void theReplayDrawsTheRecordedLabels() throws Exception {
        Path log = SHOTS.resolve("man-marking.log");
        new TeamBotsMatch(team(MAN_MARKING), Side.WEST, TeamKind.DMOD, 3, 0.5).play(log);
        RecordedMatch match = RecordedMatch.load(log);
        viewer = new ReplayViewer();
        viewer.open(match, log, ReplaySpeed.NORMAL);
        ReplayFrame f = viewer.frame();
        onEdt(() -> {
            f.slider().setValue(160);
            return null;
        });
        WorldSnapshot shown = onEdt(() -> f.field().shown());
        assertThat(shown.time().tick()).isEqualTo(160);
        assertLabelled(shown, Side.WEST, "keeper", "ball", "marks ");
        // the built-in team sets none
        assertThat(shown.robots()).filteredOn(r -> r.side() == Side.EAST).allMatch(r -> r.displayString().isEmpty());
        Screenshots.save(f, SHOTS.resolve("replay.png"));
    }

    /** Every robot of {@code side} shows a label, each starting with one of {@code roles}. */
    private static void assertLabelled(WorldSnapshot s, Side side, String... roles) {
        assertThat(s.robots()).filteredOn(r -> r.side() == side).hasSize(ObjectIds.TEAM_SIZE)
                .extracting(RobotView::displayString)
                .allMatch(label -> java.util.Arrays.stream(roles).anyMatch(label::startsWith));
    }

    private static TeamBotsTeam team(String className) throws Exception {
        Path teams = ControlPanelTest.root().resolve("teambots/target/teams");
        assertThat(teams).as("our own API teams (built by the teambots module before ui: mvn package)").isDirectory();
        return TeamBotsTeam.load(TeamPath.parse(teams.toString()), className);
    }
}
