package org.smas.match.summary;

import java.util.Locale;
import org.smas.report.Latency;
import org.smas.report.SimReport;

/** The few lines a person reads at the end of a match. */
public final class SummaryPrinter {
    private SummaryPrinter() {
    }

    public static String human(MatchReport r) {
        SimReport sim = r.sim();
        StringBuilder b = new StringBuilder();
        b.append(String.format(Locale.ROOT, "Match seed %d, %s min, %s clock, %s: west (%s) %d – %d east (%s)%n",
                r.seed(), r.minutes(), r.clock(), r.mode(), r.west(), sim.score().west(),
                sim.score().east(), r.east()));
        b.append(String.format(Locale.ROOT,
                "  %d ticks (%.1f s simulated) in %.1f s of the simulator's run: %.1f× real time (%.1f s wall in all)%n",
                sim.ticks(), sim.simulatedSeconds(), r.matchWallSeconds(), r.speedX(), r.wallSeconds()));
        MatchReport.Passes p = r.passes();
        Double pct = p.successPct();
        b.append(String.format(Locale.ROOT,
                "  passes: %d planned, %d kicked, %d completed (%s), %d to another teammate, %d intercepted, %d lost;"
                        + " apart: %d shorter than 0.25, %d open at the end%n",
                p.planned(), p.kicked(), p.completed(), pct == null ? "no pass kicked" : pct + " %",
                p.completedTeammate(), p.intercepted(), p.lost(), p.shortPasses(), p.openAtEnd()));
        b.append(String.format(Locale.ROOT, "  frames sent %d, actions applied %d, dropped %d, late or missing %d%n",
                sim.framesSent(), sim.actionsApplied(), sim.actionsDroppedTotal(), sim.lateOrMissingActions()));
        latency(b, "response_ms", sim.responseMs());
        latency(b, "network_ms", sim.networkMs());
        latency(b, "decision_ms", sim.decisionMs());
        return b.toString();
    }

    private static void latency(StringBuilder b, String name, Latency l) {
        b.append(String.format(Locale.ROOT, "  %-12s p50 %.3f  p90 %.3f  p99 %.3f  max %.3f  (n=%d)%n", name,
                l.p50(), l.p90(), l.p99(), l.max(), l.count()));
    }
}
