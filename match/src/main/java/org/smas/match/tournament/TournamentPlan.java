package org.smas.match.tournament;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import org.smas.match.MatchEngineKind;
import org.smas.match.launch.MatchConfig;
import org.smas.match.launch.SideSetup;
import org.smas.protocol.CoordinationMode;
import org.smas.protocol.Side;

/**
 * What a tournament plays: one team (or two, compared on the same seeds) on one side, west unless told, against
 * one opponent on the other side, over a range of seeds, of which this run plays its shard's share.
 *
 * @param side     the side the teams under test play
 * @param opponent the team on the other side, as written ({@link SideSetup#parse})
 */
public record TournamentPlan(List<TeamSpec> teams, Side side, String opponent, double minutes, SeedRange seeds,
                             Shard shard, MatchEngineKind engine) {

    public TournamentPlan {
        teams = List.copyOf(teams);
        if (teams.isEmpty() || teams.size() > 2) {
            throw new IllegalArgumentException("a tournament plays one team, or two compared");
        }
        if (side == null) {
            throw new IllegalArgumentException("a tournament's teams need a side");
        }
        SideSetup.parse(opponent, CoordinationMode.SYNCHRONIZED); // a bad opponent fails here; a coached one may meet ours
        if (!(minutes > 0) || Double.isInfinite(minutes)) {
            throw new IllegalArgumentException("minutes must be positive, not " + minutes);
        }
        if (teams.size() == 2 && teams.get(0).sameTeamAs(teams.get(1))) {
            throw new IllegalArgumentException("--compare needs two different teams, not '" + teams.get(0).label()
                    + "' and '" + teams.get(1).label() + "'");
        }
        Set<String> slugs = new HashSet<>();
        for (TeamSpec t : teams) {
            if (!slugs.add(t.slug())) {
                throw new IllegalArgumentException("--compare needs two teams of different names, not '" + t.label() + "' twice");
            }
        }
    }

    /** The teams on the west side against {@code east}, as before sides could be chosen. */
    public TournamentPlan(List<TeamSpec> teams, String east, double minutes, SeedRange seeds, Shard shard,
                          MatchEngineKind engine) {
        this(teams, Side.WEST, east, minutes, seeds, shard, engine);
    }

    /** One match to play. */
    public record Match(int team, TeamSpec spec, long seed) {
        /** The match's name in folders and files: {@code <team>-<seed>}. */
        public String name() {
            return spec.slug() + "-" + seed;
        }
    }

    /** The opponent's name in tables (as {@code east} was before sides could be chosen). */
    public String opponentLabel() {
        return opponent;
    }

    public boolean comparison() {
        return teams.size() == 2;
    }

    /** This shard's seeds, in order. */
    public List<Long> shardSeeds() {
        return shard.select(seeds.seeds());
    }

    /** This shard's matches, seed by seed (both sides of a comparison next to each other). */
    public List<Match> matches() {
        List<Match> out = new ArrayList<>();
        for (long seed : shardSeeds()) {
            for (int i = 0; i < teams.size(); i++) {
                out.add(new Match(i, teams.get(i), seed));
            }
        }
        return out;
    }

    /**
     * The match's configuration: a headless deterministic lockstep match with this side's options. Each match
     * draws its faults from its own seed (the side's faults seed and the match seed), so a tournament plays many
     * loss patterns, not one.
     */
    public MatchConfig config(Match m, Path logDir) {
        return MatchConfig.lockstep(m.seed(), minutes, logDir).with(b -> {
            SideSetup against = SideSetup.parse(opponent, CoordinationMode.SYNCHRONIZED);
            MatchConfig.Builder t = m.spec().apply(side == Side.WEST ? b.east(against) : b.west(against), side);
            return t.faultsSeed(org.smas.transport.fault.FaultSpec.streamSeed(t.faultsSeed(), "match-" + m.seed()));
        });
    }

    /** The plan without its shard: what every shard of one tournament has in common. */
    public ObjectNode describe() {
        ObjectNode n = JsonNodeFactory.instance.objectNode();
        n.put("seeds", seeds.toString());
        n.put("minutes", minutes);
        if (side == Side.WEST) {
            n.put("east", opponent); // as before sides could be chosen
        } else {
            n.put("side", "east");
            n.put("west", opponent);
        }
        n.put("engine", engine.label());
        com.fasterxml.jackson.databind.node.ArrayNode a = n.putArray("teams");
        teams.forEach(t -> a.add(t.toJson()));
        return n;
    }

    /** The plan with its shard (a run's {@code plan.json}). */
    public ObjectNode toJson() {
        ObjectNode n = describe();
        n.put("shard", shard.toString());
        return n;
    }

    public static TournamentPlan fromJson(JsonNode n) {
        List<TeamSpec> teams = new ArrayList<>();
        n.path("teams").forEach(t -> teams.add(TeamSpec.fromJson(t)));
        Side side = n.path("side").asText("west").equals("east") ? Side.EAST : Side.WEST;
        String opponent = side == Side.WEST ? n.path("east").asText() : n.path("west").asText();
        return new TournamentPlan(teams, side, opponent, n.path("minutes").asDouble(),
                SeedRange.parse(n.path("seeds").asText()), Shard.parse(n.path("shard").asText("1/1")),
                MatchEngineKind.parse(n.path("engine").asText()));
    }

    public TournamentPlan withShard(Shard s) {
        return new TournamentPlan(teams, side, opponent, minutes, seeds, s, engine);
    }
}
