package org.smas.match.launch;

import com.fasterxml.jackson.databind.node.ObjectNode;

import java.nio.file.Path;
import java.util.List;
import org.smas.match.summary.MatchReport;

/**
 * A match played to its end.
 *
 * @param report      the match's report
 * @param processes   every process started, with its log file and exit code
 * @param wallSeconds from the first process's start to the simulator's exit
 */
public record MatchResult(MatchReport report, List<ProcessRecord> processes, Path logDir, double wallSeconds) {

    public MatchResult {
        processes = List.copyOf(processes);
    }

    /** The report as the {@code smas match --summary} JSON (a fresh tree on each call). */
    public ObjectNode summary() {
        return report.toJson();
    }

    /** One process's name, log and exit code, and whether it had to be killed after the grace period. */
    public record ProcessRecord(String name, Path log, int exitCode, boolean killed) {
    }
}
