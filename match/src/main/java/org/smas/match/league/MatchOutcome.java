package org.smas.match.league;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;

/**
 * The few figures of a played match a league needs: the score, the match length in ticks, and each side's
 * passes (kicked and completed; zero for a side without a coach).
 */
record MatchOutcome(int goalsWest, int goalsEast, long ticks, Passes west, Passes east) {

    /** A side's passes. */
    public record Passes(long kicked, long completed) {
        public static final Passes NONE = new Passes(0, 0);
    }

    /** {@code 2-1}, west first. */
    public String score() {
        return goalsWest + "-" + goalsEast;
    }

    /** {@code west}, {@code east} or {@code draw}. */
    public String winner() {
        return goalsWest > goalsEast ? "west" : goalsWest < goalsEast ? "east" : "draw";
    }

    public ObjectNode toJson() {
        ObjectNode n = JsonNodeFactory.instance.objectNode();
        n.put("goals_west", goalsWest);
        n.put("goals_east", goalsEast);
        n.put("ticks", ticks);
        passes(n.putObject("passes_west"), west);
        passes(n.putObject("passes_east"), east);
        return n;
    }

    private static void passes(ObjectNode n, Passes p) {
        n.put("kicked", p.kicked());
        n.put("completed", p.completed());
    }

    public static MatchOutcome fromJson(JsonNode n) {
        return new MatchOutcome(n.path("goals_west").asInt(), n.path("goals_east").asInt(), n.path("ticks").asLong(),
                passes(n.path("passes_west")), passes(n.path("passes_east")));
    }

    private static Passes passes(JsonNode n) {
        return new Passes(n.path("kicked").asLong(), n.path("completed").asLong());
    }
}
