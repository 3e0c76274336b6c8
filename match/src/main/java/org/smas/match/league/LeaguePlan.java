package org.smas.match.league;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Set;
import org.smas.match.MatchEngineKind;
import org.smas.match.tournament.SeedRange;
import org.smas.match.tournament.Shard;

/**
 * What a league plays: a round robin of its teams, every pair on the same seeds, of which this run plays its
 * shard's share of the seeds. The first-named team of a pair plays west; with {@code bothSides} every pair plays
 * each seed twice, the sides swapped.
 */
record LeaguePlan(List<LeagueTeam> teams, SeedRange seeds, double minutes, boolean bothSides, Shard shard,
                         MatchEngineKind engine) {
    public static final String FILE = "plan.json";

    public LeaguePlan {
        teams = List.copyOf(teams);
        if (teams.size() < 2) {
            throw new IllegalArgumentException("a league needs at least two teams");
        }
        Set<String> slugs = new HashSet<>();
        for (LeagueTeam t : teams) {
            if (!slugs.add(t.slug())) {
                throw new IllegalArgumentException("team '" + t.label() + "' is named twice");
            }
        }
        if (!(minutes > 0) || Double.isInfinite(minutes)) {
            throw new IllegalArgumentException("minutes must be positive, not " + minutes);
        }
    }

    /** This shard's fixtures: seed by seed, then pair by pair in the teams' order, then the swapped sides. */
    public List<Fixture> fixtures() {
        List<Fixture> out = new ArrayList<>();
        for (long seed : shard.select(seeds.seeds())) {
            for (int i = 0; i < teams.size(); i++) {
                for (int j = i + 1; j < teams.size(); j++) {
                    out.add(new Fixture(seed, teams.get(i), teams.get(j), minutes));
                    if (bothSides) {
                        out.add(new Fixture(seed, teams.get(j), teams.get(i), minutes));
                    }
                }
            }
        }
        return out;
    }

    /** The fixtures of one seed for every pair and side: one of each kind the league plays. */
    public List<Fixture> pairings() {
        return withShard(Shard.WHOLE).fixtures().subList(0, teams.size() * (teams.size() - 1) / (bothSides ? 1 : 2));
    }

    public LeaguePlan withShard(Shard s) {
        return new LeaguePlan(teams, seeds, minutes, bothSides, s, engine);
    }

    /** The plan without its shard: what every shard of one league has in common. */
    public ObjectNode describe() {
        ObjectNode n = JsonNodeFactory.instance.objectNode();
        n.put("seeds", seeds.toString());
        n.put("minutes", minutes);
        n.put("both_sides", bothSides);
        n.put("engine", engine.label());
        ArrayNode a = n.putArray("teams");
        teams.forEach(t -> a.add(t.toJson()));
        return n;
    }

    /** The plan with its shard (a run's {@code plan.json}). */
    public ObjectNode toJson() {
        return describe().put("shard", shard.toString());
    }

    public static LeaguePlan fromJson(JsonNode n) {
        List<LeagueTeam> teams = new ArrayList<>();
        n.path("teams").forEach(t -> teams.add(LeagueTeam.fromJson(t)));
        return new LeaguePlan(teams, SeedRange.parse(n.path("seeds").asText()), n.path("minutes").asDouble(),
                n.path("both_sides").asBoolean(), Shard.parse(n.path("shard").asText("1/1")),
                MatchEngineKind.parse(n.path("engine").asText()));
    }
}
