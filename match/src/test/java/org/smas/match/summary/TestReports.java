package org.smas.match.summary;

import java.util.List;
import java.util.Map;
import org.smas.report.CoachReport;
import org.smas.report.InstructionCopies;
import org.smas.report.Latency;
import org.smas.report.PassCounts;
import org.smas.report.PassRecord;
import org.smas.report.Score;
import org.smas.report.SimReport;

/** Made-up reports for tests: a simulator's report with the figures a test sets, zeros elsewhere. */
public final class TestReports {
    public static final Latency NONE = new Latency(0, 0, 0, 0, 0, 0, List.of());

    private TestReports() {
    }

    /** 25 ms ticks. */
    public static SimReport sim(Score score, long ticks, PassCounts passes, Map<String, Long> dropped,
                                Latency response, double wallSeconds) {
        return sim(score, ticks, passes, List.of(), dropped, response, wallSeconds);
    }

    /** Likewise with the passes one by one ({@code pass_list}). */
    public static SimReport sim(Score score, long ticks, PassCounts passes, List<PassRecord> passList,
                                Map<String, Long> dropped, Latency response, double wallSeconds) {
        return new SimReport(1, 1, 25, "lockstep", "remote", "dmod", score, ticks, true, List.of(), ticks, 0, 0,
                dropped, new InstructionCopies(0, 0), 0, 0, 0, 0, 0, response, NONE, NONE, passes, passList, null,
                wallSeconds, ticks / wallSeconds, null, null, null);
    }

    public static SimReport sim(Score score, long ticks, PassCounts passes, double wallSeconds) {
        return sim(score, ticks, passes, Map.of(), NONE, wallSeconds);
    }

    public static CoachReport coach(long goalieSwaps, long passesPlanned) {
        return new CoachReport(5, 0, 5, goalieSwaps, passesPlanned, 0, 0, 0, 0,
                new CoachReport.DecisionTimes(0, 0, 0, 0), Map.of("received", passesPlanned));
    }
}
