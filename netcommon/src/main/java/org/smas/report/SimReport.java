package org.smas.report;

import com.fasterxml.jackson.annotation.JsonInclude;
import java.util.List;
import java.util.Map;

/**
 * The simulator's report of a match (its {@code --summary FILE}): the set-up, the ground truth (score,
 * goals, passes), the traffic, response times and wall time. Counts by cause stay maps keyed by the cause's
 * label, since the causes are the simulator's to name.
 *
 * @param complete             whether the match ran to its full time
 * @param actionsDropped       actions refused, by reason
 * @param situations           a series' situations in order (null for a match); score, ticks and passes are
 *                             then its last situation's
 * @param wallSeconds          the simulator's run time (from its wait for the robots, without its start-up)
 * @param inputRejected        datagrams the simulator's ports refused, by port and cause (processes only)
 * @param control              who may command a robot, and what was refused (processes only)
 * @param faults               what the fault layer did
 */
public record SimReport(long seed, double minutes, int tickMs, String clock, String west, String east, Score score,
                        long ticks, boolean complete, List<GoalRecord> goals, long framesSent, long sendFailures,
                        long actionsApplied, Map<String, Long> actionsDropped, InstructionCopies instructionCopies,
                        long speedsClamped, long failsafeStops, long lateOrMissingActions, long lockstepTimeouts,
                        long realtimeOverruns, Latency responseMs, Latency networkMs, Latency decisionMs,
                        PassCounts passes, List<PassRecord> passList,
                        @JsonInclude(JsonInclude.Include.NON_NULL) List<SituationResult> situations,
                        double wallSeconds, double ticksPerSecond,
                        @JsonInclude(JsonInclude.Include.NON_NULL) Map<String, Object> inputRejected,
                        @JsonInclude(JsonInclude.Include.NON_NULL) Map<String, Object> control,
                        @JsonInclude(JsonInclude.Include.NON_NULL) FaultReport faults) {

    /** Simulated seconds of the ticks played. */
    public double simulatedSeconds() {
        return ticks * tickMs / 1000.0;
    }

    /** Actions dropped, all reasons together. */
    public long actionsDroppedTotal() {
        return actionsDropped.values().stream().mapToLong(Long::longValue).sum();
    }

    /** This report with the extras only a simulator process has (its ports' refusals and the fault layer). */
    public SimReport withProcessExtras(Map<String, Object> inputRejected, Map<String, Object> control,
                                       FaultReport faults) {
        return new SimReport(seed, minutes, tickMs, clock, west, east, score, ticks, complete, goals, framesSent,
                sendFailures, actionsApplied, actionsDropped, instructionCopies, speedsClamped, failsafeStops,
                lateOrMissingActions, lockstepTimeouts, realtimeOverruns, responseMs, networkMs, decisionMs, passes,
                passList, situations, wallSeconds, ticksPerSecond, inputRejected, control, faults);
    }
}
