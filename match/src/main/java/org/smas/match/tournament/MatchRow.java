package org.smas.match.tournament;

import com.fasterxml.jackson.databind.JsonNode;
import java.util.List;
import org.smas.protocol.Side;

/**
 * One match of a tournament as a row of figures, read from its match summary. Goals "for" are the team
 * under test's (west unless the tournament plays it east), "against" its opponent's.
 *
 * @param team        the west team's label in the tournament (e.g. {@code coached --pass-policy smart})
 * @param passesShort passes shorter than 0.25, not among the kicked (docs/PASSES.md, "Honest count")
 */
record MatchRow(String team, long seed, String west, String east, int goalsFor, int goalsAgainst, long ticks,
                       long passesPlanned, long passesKicked, long passesCompleted, long passesCompletedTeammate,
                       long passesIntercepted, long passesLost, long goalieSwaps, long passesShort) {

    public static final List<String> CSV_COLUMNS = List.of("team", "seed", "status", "west", "east", "goals_for",
            "goals_against", "result", "ticks", "passes_planned", "passes_kicked", "passes_completed",
            "passes_completed_teammate", "passes_intercepted", "passes_lost", "pass_success_pct", "goalie_swaps",
            "passes_short");

    /** The row of a {@code smas match --summary} JSON; {@code team} names the west team that played it. */
    public static MatchRow of(String team, JsonNode s) {
        return of(team, Side.WEST, s);
    }

    /**
     * Likewise for a team that played {@code side}: its goals are "for", the other side's "against"; its passes are
     * its side's ({@code passes_by_side}; a summary written before it had them counts the match's {@code passes}),
     * and so are its planned passes and goalie swaps (its own coach's, {@code coach_by_side}; a summary without them
     * per side has the first coach's).
     */
    public static MatchRow of(String team, Side side, JsonNode s) {
        String ours = side == Side.WEST ? "west" : "east";
        String theirs = side == Side.WEST ? "east" : "west";
        JsonNode own = s.path("passes_by_side").path(ours);
        JsonNode p = own.isMissingNode() ? s.path("passes") : own;
        JsonNode ownCoach = s.path("coach_by_side").path(ours);
        JsonNode coach = ownCoach.isMissingNode() ? s.path("coach") : ownCoach;
        return new MatchRow(team, s.path("seed").asLong(), s.path("west").asText(), s.path("east").asText(),
                s.path("score").path(ours).asInt(), s.path("score").path(theirs).asInt(), s.path("ticks").asLong(),
                (p.has("planned") ? p : s.path("passes")).path("planned").asLong(), p.path("kicked").asLong(),
                p.path("completed").asLong(),
                p.path("completed_teammate").asLong(), p.path("intercepted").asLong(), p.path("lost").asLong(),
                coach.path("goalie_swaps").asLong(), p.path("short").asLong());
    }

    /** W, D or L for the west team. */
    public String result() {
        return goalsFor > goalsAgainst ? "W" : goalsFor == goalsAgainst ? "D" : "L";
    }

    /** 1 for a win, ½ for a draw, 0 for a loss. */
    public double points() {
        return goalsFor > goalsAgainst ? 1 : goalsFor == goalsAgainst ? 0.5 : 0;
    }

    public int goalDiff() {
        return goalsFor - goalsAgainst;
    }

    /** Completed over kicked, in percent; NaN when no pass was kicked. */
    public double passSuccessPct() {
        return passesKicked == 0 ? Double.NaN : 100.0 * passesCompleted / passesKicked;
    }

    public String csv() {
        return String.join(",", Csv.field(team), Long.toString(seed), "ok", Csv.field(west), Csv.field(east),
                Integer.toString(goalsFor), Integer.toString(goalsAgainst), result(), Long.toString(ticks),
                Long.toString(passesPlanned), Long.toString(passesKicked), Long.toString(passesCompleted),
                Long.toString(passesCompletedTeammate), Long.toString(passesIntercepted), Long.toString(passesLost),
                passesKicked == 0 ? "" : Csv.number(passSuccessPct()), Long.toString(goalieSwaps),
                Long.toString(passesShort));
    }

    /** The row of a match that was not played to its end: its team and seed, no figures. */
    public static String failedCsv(String team, long seed, String west, String east) {
        StringBuilder b = new StringBuilder(String.join(",", Csv.field(team), Long.toString(seed), "failed",
                Csv.field(west), Csv.field(east)));
        b.append(",".repeat(CSV_COLUMNS.size() - 5));
        return b.toString();
    }
}
