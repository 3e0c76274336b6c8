package org.smas.sim.series;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import org.smas.report.SituationResult;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.smas.protocol.GameState;
import org.smas.sim.EngineSettings;
import org.smas.sim.MatchEngine;
import org.smas.sim.MatchListener;
import org.smas.sim.WorldSnapshot;
import org.smas.sim.play.MatchSetup;
import org.smas.sim.play.TeamKind;
import org.smas.sim.team.TeamRoster;

class SituationSeriesTest {

    private static Situation at(int number, double ballX, double kickWithin) {
        return new Situation(number, 100 + number, ballX, 0.3,
                List.of(new Situation.Placement(8, ballX - 0.1, 0.3, 0), new Situation.Placement(13, 0.9, -0.5, 3)),
                Set.of(13), kickWithin);
    }

    @Test
    void playsEachSituationFromItsArrangementUntilItsKickWindowPassesWithoutAPass() {
        EngineSettings settings = EngineSettings.inProcess(MatchSetup.of(1, 0.25, TeamKind.BASELINE, TeamKind.DMOD));
        MatchEngine engine = new MatchEngine(settings, TeamRoster.of(settings.setup(), null));
        SituationSeries series = new SituationSeries(List.of(at(1, -0.2, 0.5), at(2, 0.4, 1)));
        engine.playSeries(series);
        List<WorldSnapshot> setUps = new ArrayList<>();
        List<WorldSnapshot> frozen13 = new ArrayList<>();
        engine.addListener(new MatchListener() {
            @Override
            public void afterTick(WorldSnapshot s) {
                if (s.time().state() == GameState.WAITING) {
                    setUps.add(s);
                } else if (s.time().state() == GameState.RUNNING) {
                    frozen13.add(s);
                }
            }
        });
        engine.run();

        List<SituationResult> results = series.results();
        assertThat(results).extracting(SituationResult::number).containsExactly(1, 2);
        assertThat(results).extracting(SituationResult::seed).containsExactly(101L, 102L);
        // 0.5 s and 1 s at 25 ms a tick, no pass (nobody is told to pass)
        assertThat(results).extracting(SituationResult::ticks).containsExactly(20L, 40L);
        assertThat(results).extracting(SituationResult::end).containsOnly("not_kicked");
        // the second situation is shown in its waiting frames as arranged: ball at rest where it was put
        assertThat(setUps).isNotEmpty().allSatisfy(s -> {
            assertThat(s.ball().x()).isEqualTo(0.4);
            assertThat(s.ball().y()).isEqualTo(0.3);
        });
        // a frozen robot stays where it was put, in both situations
        assertThat(frozen13).allSatisfy(s -> {
            assertThat(s.robots().get(13 - 6).x()).isEqualTo(0.9);
            assertThat(s.robots().get(13 - 6).y()).isEqualTo(-0.5);
        });
    }
}
