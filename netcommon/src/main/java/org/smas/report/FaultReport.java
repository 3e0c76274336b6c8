package org.smas.report;

import com.fasterxml.jackson.annotation.JsonInclude;
import org.smas.transport.fault.FaultStats;

/**
 * What the fault layer did to each stream it faulted.
 *
 * @param instructions the coach's instructions (in-process only: the coach process keeps its own count)
 */
public record FaultReport(String spec, long seed, FaultStats visionFrames, FaultStats actions,
                          @JsonInclude(JsonInclude.Include.NON_NULL) FaultStats instructions) {
}
