package org.smas.match.tournament;

import java.util.List;
import java.util.Queue;
import java.util.Set;
import java.util.concurrent.ConcurrentLinkedQueue;
import java.util.concurrent.atomic.AtomicInteger;
import org.smas.match.MatchRunner;
import org.smas.match.launch.MatchConfig;
import org.smas.match.launch.MatchFailure;
import org.smas.match.launch.MatchResult;
import org.smas.match.summary.MatchReport;
import org.smas.match.summary.TestReports;
import org.smas.report.CoachReport;
import org.smas.report.PassCounts;
import org.smas.report.Score;
import org.smas.report.SimReport;

/**
 * Plays no match: makes up a summary from the seed and the team (scores, passes and swaps that vary with
 * both), through the real match report, and fails on the seeds it is told to. Counts its calls.
 */
final class FakeRunner implements MatchRunner {
    final AtomicInteger calls = new AtomicInteger();
    final Queue<MatchConfig> configs = new ConcurrentLinkedQueue<>();
    private final Set<Long> failing;

    FakeRunner(Long... failing) {
        this.failing = Set.of(failing);
    }

    @Override
    public MatchResult play(MatchConfig c) throws MatchFailure {
        calls.incrementAndGet();
        configs.add(c);
        if (failing.contains(c.game().seed())) {
            throw new MatchFailure("coach", "coach exited with 3 before the match ended");
        }
        long s = c.game().seed();
        int bonus = c.west().coachArgs().contains("smart") ? 1 : 0;
        int team = c.remoteWest() ? 0 : 1;
        long kicked = 10 + s % 6 + bonus;
        // the wall time varies, and must not reach the aggregate
        SimReport sim = TestReports.sim(new Score((int) ((s * 7 + team) % 4) + (s % 3 == 0 ? bonus : 0),
                        (int) ((s * 5 + 1) % 3)), Math.round(c.game().minutes() * 60 * 40),
                new PassCounts(kicked, kicked - 2 - s % 3, 1, s % 3, 1, 0), 1.0 + s % 5);
        CoachReport coach = c.remoteWest() ? TestReports.coach(s % 4, kicked + 2) : null;
        return new MatchResult(MatchReport.of(c, sim, coach, 2.0 + s), List.of(), c.outputs().logDir(), 2.0 + s);
    }
}
