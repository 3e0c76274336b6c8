package org.smas.match.league;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import org.smas.match.summary.JsonFiles;

/**
 * What a league folder holds of its matches: each played fixture's outcome in {@code matches/<name>.json} and
 * the failed ones in {@code failures.json}. Read back in the plan's fixture order, so however the matches were
 * played (any {@code --jobs}, any shards) the same results come out in the same order.
 */
record LeagueResults(LeaguePlan plan, List<Played> played, List<Failure> failures) {
    public static final String MATCHES = "matches";
    public static final String FAILURES = "failures.json";

    /** Writes one played fixture's outcome. */
    static void write(Path dir, Played p) throws IOException {
        ObjectNode n = p.outcome().toJson();
        n.put("seed", p.fixture().seed());
        n.put("west", p.fixture().west().label());
        n.put("east", p.fixture().east().label());
        JsonFiles.write(dir.resolve(MATCHES).resolve(p.fixture().name() + ".json"), n);
    }

    static void writeFailures(Path dir, List<Failure> failures) throws IOException {
        ArrayNode a = JsonNodeFactory.instance.arrayNode();
        for (Failure f : failures) {
            a.addObject().put("match", f.fixture().name()).put("reason", f.reason());
        }
        JsonFiles.write(dir.resolve(FAILURES), a);
    }

    /** The results in {@code dir} of {@code plan}'s fixtures; refuses a folder that lacks any of them. */
    public static LeagueResults load(Path dir, LeaguePlan plan) throws IOException {
        Map<String, String> failed = new TreeMap<>();
        Path failFile = dir.resolve(FAILURES);
        if (Files.isRegularFile(failFile)) {
            for (JsonNode f : JsonFiles.MAPPER.readTree(failFile.toFile())) {
                failed.put(f.path("match").asText(), f.path("reason").asText());
            }
        }
        List<Played> played = new ArrayList<>();
        List<Failure> failures = new ArrayList<>();
        for (Fixture f : plan.fixtures()) {
            Path file = dir.resolve(MATCHES).resolve(f.name() + ".json");
            if (Files.isRegularFile(file)) {
                played.add(new Played(f, MatchOutcome.fromJson(JsonFiles.readObject(file))));
            } else if (failed.containsKey(f.name())) {
                failures.add(new Failure(f, failed.get(f.name())));
            } else {
                throw new IllegalArgumentException(dir + ": shard " + plan.shard() + " is not complete: no result for "
                        + f.pair() + " seed " + f.seed());
            }
        }
        return new LeagueResults(plan, played, failures);
    }

    /** The plan a league folder holds. */
    public static LeaguePlan plan(Path dir) throws IOException {
        Path file = dir.resolve(LeaguePlan.FILE);
        if (!Files.isRegularFile(file)) {
            throw new IllegalArgumentException(dir + " holds no league (no " + LeaguePlan.FILE + ")");
        }
        return LeaguePlan.fromJson(JsonFiles.readObject(file));
    }

    /** All shards' results as one unsharded league's, in its fixture order. */
    static LeagueResults merge(LeaguePlan whole, List<LeagueResults> shards) {
        Map<String, Played> played = new TreeMap<>();
        Map<String, Failure> failed = new TreeMap<>();
        for (LeagueResults s : shards) {
            s.played().forEach(p -> played.put(p.fixture().name(), p));
            s.failures().forEach(f -> failed.put(f.fixture().name(), f));
        }
        List<Played> p = new ArrayList<>();
        List<Failure> f = new ArrayList<>();
        for (Fixture x : whole.fixtures()) {
            if (played.containsKey(x.name())) {
                p.add(played.get(x.name()));
            } else if (failed.containsKey(x.name())) {
                f.add(failed.get(x.name()));
            }
        }
        return new LeagueResults(whole, p, f);
    }
}
