package org.smas.report;

import java.util.Map;

/**
 * What the coach did in a match; its process writes it with {@code --report FILE} when it stops.
 *
 * @param permitsHeld   permits on live connections at the end
 * @param frames        vision frames decided
 * @param framesDropped frames skipped because the decision thread was behind
 * @param decisionUs    per-frame decision time, µs
 * @param passEnds      how many planned passes ended for each reason (the coach's {@code PassEnd}, lower case);
 *                      {@code null} in a report written before it had them
 */
public record CoachReport(long permitsGranted, long permitsDeclined, long permitsHeld, long goalieSwaps,
                          long passesPlanned, long instructionsSent, long instructionsDropped, long frames,
                          long framesDropped, DecisionTimes decisionUs, Map<String, Long> passEnds) {

    /** Decision-time figures in µs, rounded to 0.1. */
    public record DecisionTimes(double mean, double p50, double p99, double max) {
        public static DecisionTimes rounded(double mean, double p50, double p99, double max) {
            return new DecisionTimes(round1(mean), round1(p50), round1(p99), round1(max));
        }

        private static double round1(double v) {
            return Math.round(v * 10) / 10.0;
        }
    }
}
