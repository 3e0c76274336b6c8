package org.smas.match.experiments;

import com.fasterxml.jackson.databind.JsonNode;

import java.util.List;

/** Wins, draws, losses and goals of the west team over a series of matches. */
record TeamRecord(String label, int matches, int wins, int draws, int losses, long goalsFor,
                         long goalsAgainst) {

    public static TeamRecord of(String label, List<? extends JsonNode> summaries) {
        int w = 0;
        int d = 0;
        int l = 0;
        long gf = 0;
        long ga = 0;
        for (JsonNode s : summaries) {
            int west = s.path("score").path("west").asInt();
            int east = s.path("score").path("east").asInt();
            gf += west;
            ga += east;
            if (west > east) {
                w++;
            } else if (west == east) {
                d++;
            } else {
                l++;
            }
        }
        return new TeamRecord(label, summaries.size(), w, d, l, gf, ga);
    }

    /** Goals for ÷ goals against (∞ when the opponent scored none but we did). */
    public double goalRatio() {
        if (goalsAgainst == 0) {
            return goalsFor == 0 ? 1.0 : Double.POSITIVE_INFINITY;
        }
        return (double) goalsFor / goalsAgainst;
    }

    public double winPct() {
        return matches == 0 ? 0 : 100.0 * wins / matches;
    }
}
