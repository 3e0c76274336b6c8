package org.smas.ui.panel;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.nio.file.Path;
import java.util.LinkedHashMap;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.smas.geom.Field;
import org.smas.protocol.GameState;

/** The panel's pure parts: field scaling, the clock, when Start may be pressed, the summary text. */
class PanelPartsTest {

    @Test
    void theFieldAtItsPreferredSizeIsDrawnAtTheDesignsScale() {
        int w = (int) Math.round((Field.LENGTH + 2 * Field.GOAL_DEPTH) * Field.PIXELS_PER_UNIT) + 2 * FieldScale.PADDING;
        int h = (int) Math.round(Field.WIDTH * Field.PIXELS_PER_UNIT) + 2 * FieldScale.PADDING;
        FieldScale f = FieldScale.fit(w, h);
        assertThat(f.zoomPercent()).isCloseTo(100, within(0.5));
        assertThat(f.x(0)).isEqualTo(w / 2.0);
        assertThat(f.y(0)).isEqualTo(h / 2.0);
        assertThat(f.y(Field.HALF_WIDTH)).as("field y points up on the screen").isLessThan(f.y(0));
    }

    @Test
    void resizingScalesTheFieldAndKeepsItsAspectRatioAndGoalsInside() {
        for (int[] size : new int[][] {{1200, 400}, {500, 900}, {2000, 1100}, {300, 200}}) {
            FieldScale f = FieldScale.fit(size[0], size[1]);
            double left = f.x(-Field.HALF_LENGTH - Field.GOAL_DEPTH);
            double right = f.x(Field.HALF_LENGTH + Field.GOAL_DEPTH);
            double top = f.y(Field.HALF_WIDTH);
            double bottom = f.y(-Field.HALF_WIDTH);
            assertThat(left).isGreaterThanOrEqualTo(0);
            assertThat(right).isLessThanOrEqualTo(size[0]);
            assertThat(top).isGreaterThanOrEqualTo(0);
            assertThat(bottom).isLessThanOrEqualTo(size[1]);
            // one scale for both axes, and one of them is filled up to the padding
            assertThat((f.x(Field.HALF_LENGTH) - f.x(-Field.HALF_LENGTH)) / (bottom - top))
                    .isCloseTo(Field.LENGTH / Field.WIDTH, within(1e-9));
            boolean fillsWidth = Math.abs(right - left - (size[0] - 2 * FieldScale.PADDING)) < 1e-6;
            boolean fillsHeight = Math.abs(bottom - top - (size[1] - 2 * FieldScale.PADDING)) < 1e-6;
            assertThat(fillsWidth || fillsHeight).isTrue();
        }
        assertThat(FieldScale.fit(2000, 1100).pixelsPerUnit()).isGreaterThan(FieldScale.fit(1000, 550).pixelsPerUnit());
    }

    @Test
    void theClockShowsMinutesSecondsAndTenths() {
        assertThat(MatchClock.format(0)).isEqualTo("0:00.0");
        assertThat(MatchClock.format(0.025 * 41)).isEqualTo("0:01.0");
        assertThat(MatchClock.format(65.37)).isEqualTo("1:05.3");
        assertThat(MatchClock.format(3600)).isEqualTo("60:00.0");
        assertThat(MatchClock.of(1.5, 300)).isEqualTo("0:01.5 / 5:00.0");
    }

    @Test
    void startNeedsTheCoachAndFivePermitsAndSaysWhatIsMissing() {
        assertThat(StartRule.whyNot(GameState.WAITING, CoachLauncher.State.IDLE, null, 0, 0, 5))
                .isEqualTo("Start the coach first (C)");
        assertThat(StartRule.whyNot(GameState.WAITING, CoachLauncher.State.STARTING, null, 0, 0, 5)).contains("starting");
        assertThat(StartRule.whyNot(GameState.WAITING, CoachLauncher.State.FAILED, "Address already in use", 0, 0, 5))
                .contains("Address already in use").contains("retry");
        assertThat(StartRule.whyNot(GameState.WAITING, CoachLauncher.State.RUNNING, null, 3, 3, 5))
                .startsWith("3 of 5 robots connected");
        // permits count with the panel's own coach, even when a robot has not subscribed to vision yet
        assertThat(StartRule.whyNot(GameState.WAITING, CoachLauncher.State.RUNNING, null, 5, 4, 5)).isNull();
        assertThat(StartRule.whyNot(GameState.WAITING, CoachLauncher.State.RUNNING, null, 4, 5, 5)).isNotNull();
        assertThat(StartRule.whyNot(GameState.RUNNING, CoachLauncher.State.RUNNING, null, 5, 5, 5)).isNotNull();
        assertThat(StartRule.whyNot(GameState.ENDED, CoachLauncher.State.RUNNING, null, 5, 5, 5)).contains("ended");
        // built-in teams only: nothing to wait for
        assertThat(StartRule.whyNot(GameState.WAITING, CoachLauncher.State.IDLE, null, 0, 0, 0)).isNull();
        // coached from another process (smas match): five robots on vision are enough, four are not
        assertThat(StartRule.whyNot(GameState.WAITING, CoachLauncher.State.IDLE, null, 0, 5, 5)).isNull();
        assertThat(StartRule.whyNot(GameState.WAITING, CoachLauncher.State.IDLE, null, 0, 4, 5)).isNotNull();
    }

    @Test
    void theSummaryNamesScorePassesPercentilesAndTheLog() {
        Map<String, Object> s = new LinkedHashMap<>();
        s.put("west", "remote");
        s.put("east", "dmod");
        s.put("score", Map.of("west", 3, "east", 1));
        s.put("ticks", 144000L);
        s.put("tick_ms", 25);
        s.put("complete", true);
        s.put("passes", Map.of("started", 10, "completed", 7, "intercepted", 2, "out_of_play", 1, "expired", 0));
        s.put("response_ms", Map.of("p50", 1.25, "p90", 2.5, "p99", 9.75, "max", 20.0, "count", 5000L));
        s.put("network_ms", Map.of("p50", 0.5, "p90", 1.0, "p99", 2.0, "max", 3.0, "count", 5000L));
        s.put("decision_ms", Map.of("p50", 0.75, "p90", 1.5, "p99", 7.75, "max", 17.0, "count", 5000L));
        s.put("frames_sent", 144001L);
        s.put("late_or_missing_actions", 12L);
        String text = SummaryText.of(s, Path.of("/tmp/m.log"));
        assertThat(text).contains("west 3 : 1 east", "10 started, 7 completed, 2 intercepted", "p50 1.25 ms",
                "p99 9.75 ms", "(5000 actions)", "full match", "/tmp/m.log");
        assertThat(SummaryText.of(s, null)).contains("Match log        none");
    }
}
