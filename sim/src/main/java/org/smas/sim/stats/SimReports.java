package org.smas.sim.stats;

import java.util.LinkedHashMap;
import java.util.Locale;
import java.util.Map;
import org.smas.protocol.Side;
import org.smas.report.GoalRecord;
import org.smas.report.InstructionCopies;
import org.smas.report.Score;
import org.smas.report.SimReport;
import org.smas.sim.MatchEngine;
import org.smas.sim.net.ActionIntake;
import org.smas.sim.net.DropReason;
import org.smas.sim.play.Match;

/** The simulator's report of an engine's match ({@code --summary FILE}): score, goals, traffic, response times, passes. */
public final class SimReports {
    private SimReports() {
    }

    /** The report of an ended (or ending) match; a process adds its ports' extras. */
    public static SimReport of(MatchEngine engine) {
        Match match = engine.match();
        ActionIntake intake = engine.intake();
        Map<String, Long> dropped = new LinkedHashMap<>();
        for (DropReason r : DropReason.values()) {
            dropped.put(r.label(), intake.dropped(r));
        }
        double wall = engine.wallNanos() / 1e9;
        return new SimReport(match.setup().seed(), match.setup().minutes(), match.setup().tickMs(),
                engine.settings().clock().label(), match.setup().west().label(), match.setup().east().label(),
                new Score(match.scoreWest(), match.scoreEast()), match.tick(), match.finished(),
                match.goals().stream()
                        .map(g -> new GoalRecord(g.tick(), g.side().name().toLowerCase(Locale.ROOT))).toList(),
                engine.counters().framesSent(), engine.sendFailures(), intake.applied(), dropped,
                new InstructionCopies(
                        engine.instructions(Side.WEST).accepted() + engine.instructions(Side.EAST).accepted(),
                        engine.instructions(Side.WEST).unknownFrame() + engine.instructions(Side.EAST).unknownFrame()),
                intake.clamped(), intake.failsafeStops(), engine.counters().lateOrMissing(),
                engine.counters().lockstepTimeouts(), engine.counters().realtimeOverruns(), engine.latency().responseMs(), engine.latency().networkMs(),
                engine.latency().decisionMs(), engine.passes().counts(), engine.passes().records(),
                // a series: score, ticks and passes above are its last situation's; each one's outcome is here
                engine.series() == null ? null : engine.series().results(),
                wall, wall > 0 ? match.tick() / wall : 0.0, null, null, null);
    }
}
