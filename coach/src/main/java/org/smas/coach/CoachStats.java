package org.smas.coach;

import java.util.Locale;
import java.util.Map;
import org.smas.report.CoachReport;

/**
 * What the coach did so far.
 *
 * @param permitsHeld         permits on live connections now
 * @param permitsGranted      grants so far (reconnects included)
 * @param permitsDeclined     declines so far
 * @param frames              vision frames decided
 * @param framesDropped       frames skipped because the decision thread was behind
 * @param goalieSwaps         goalie swaps made
 * @param passesPlanned       passes planned
 * @param instructionsSent    instructions queued to robots
 * @param instructionsDropped instructions refused by a full outbound queue
 * @param decisionMeanMicros  mean per-frame decision time
 * @param decisionP50Micros   median per-frame decision time
 * @param decisionP99Micros   99th percentile
 * @param decisionMaxMicros   maximum
 * @param passEnds            how many planned passes ended for each reason ({@code PassEnd}, lower case)
 */
public record CoachStats(int permitsHeld, long permitsGranted, long permitsDeclined, long frames,
                         long framesDropped, long goalieSwaps, long passesPlanned, long instructionsSent,
                         long instructionsDropped, double decisionMeanMicros, double decisionP50Micros,
                         double decisionP99Micros, double decisionMaxMicros, Map<String, Long> passEnds) {

    /** The report the match launcher reads (decision times rounded to 0.1 µs, as the console prints them). */
    public CoachReport report() {
        return new CoachReport(permitsGranted, permitsDeclined, permitsHeld, goalieSwaps, passesPlanned,
                instructionsSent, instructionsDropped, frames, framesDropped, CoachReport.DecisionTimes.rounded(
                        decisionMeanMicros, decisionP50Micros, decisionP99Micros, decisionMaxMicros), passEnds);
    }

    /** A few lines for the console. */
    public String summary() {
        return String.format(Locale.ROOT,
                "coach: %d frames decided (%d dropped), decision time mean %.1f µs, p50 %.1f µs, p99 %.1f µs, "
                        + "max %.1f µs%n"
                        + "coach: permits %d granted, %d declined, %d held; %d goalie swaps, %d passes planned; "
                        + "instructions %d sent, %d dropped",
                frames, framesDropped, decisionMeanMicros, decisionP50Micros, decisionP99Micros, decisionMaxMicros,
                permitsGranted, permitsDeclined, permitsHeld, goalieSwaps, passesPlanned, instructionsSent,
                instructionsDropped);
    }
}
