package org.smas.match.experiments;

import com.fasterxml.jackson.databind.JsonNode;

import java.util.List;

/** Pass outcomes summed over matches; success = 100 × completed ÷ kicked (docs/PASSES.md). */
record PassTotals(long planned, long kicked, long completed, long completedTeammate, long intercepted,
                         long lost) {

    public static PassTotals of(List<? extends JsonNode> summaries) {
        long[] t = new long[6];
        String[] keys = {"planned", "kicked", "completed", "completed_teammate", "intercepted", "lost"};
        for (JsonNode s : summaries) {
            for (int i = 0; i < keys.length; i++) {
                t[i] += s.path("passes").path(keys[i]).asLong();
            }
        }
        return new PassTotals(t[0], t[1], t[2], t[3], t[4], t[5]);
    }

    /** Percent of kicked passes the intended receiver got, or NaN when none was kicked. */
    public double successPct() {
        return kicked == 0 ? Double.NaN : 100.0 * completed / kicked;
    }

    /** Percent of kicked passes that stayed with the team (intended receiver or another teammate). */
    public double keptPct() {
        return kicked == 0 ? Double.NaN : 100.0 * (completed + completedTeammate) / kicked;
    }
}
