package org.smas.match.tournament;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.stream.Stream;
import org.smas.match.summary.JsonFiles;

/**
 * What one tournament folder holds, read back for {@code smas tournament merge}: its plan, its match
 * summaries and its failures. Refuses a folder that is not a finished run of its plan.
 */
record ShardResults(Path dir, TournamentPlan plan, Map<String, ObjectNode> summaries, List<MatchRow> rows,
                           List<FailedMatch> failures) {
    public static final String PLAN = "plan.json";

    public static ShardResults load(Path dir) throws IOException {
        Path planFile = dir.resolve(PLAN);
        if (!Files.isRegularFile(planFile)) {
            throw new IllegalArgumentException(dir + " holds no tournament (no " + PLAN + ")");
        }
        TournamentPlan plan = TournamentPlan.fromJson(JsonFiles.readObject(planFile));
        Map<String, String> labelOf = new TreeMap<>();
        plan.matches().forEach(m -> labelOf.put(m.name(), m.spec().label()));
        Map<String, ObjectNode> summaries = new TreeMap<>();
        List<MatchRow> rows = new ArrayList<>();
        Path matches = dir.resolve("matches");
        if (Files.isDirectory(matches)) {
            try (Stream<Path> s = Files.list(matches)) {
                for (Path p : s.filter(f -> f.getFileName().toString().endsWith(".json")).sorted().toList()) {
                    String name = p.getFileName().toString().replaceFirst("\\.json$", "");
                    if (labelOf.containsKey(name)) {
                        ObjectNode summary = JsonFiles.readObject(p);
                        summaries.put(name, summary);
                        rows.add(MatchRow.of(labelOf.get(name), plan.side(), summary));
                    }
                }
            }
        }
        List<FailedMatch> failures = new ArrayList<>();
        Path failFile = dir.resolve(TournamentReport.FAILURES);
        if (Files.isRegularFile(failFile)) {
            for (JsonNode f : JsonFiles.MAPPER.readTree(failFile.toFile())) {
                failures.add(FailedMatch.fromJson(f));
            }
        }
        Set<String> accounted = new HashSet<>(summaries.keySet());
        for (FailedMatch f : failures) {
            plan.teams().stream().filter(t -> t.label().equals(f.team())).findFirst()
                    .ifPresent(t -> accounted.add(t.slug() + "-" + f.seed()));
        }
        for (TournamentPlan.Match m : plan.matches()) {
            if (!accounted.contains(m.name())) {
                throw new IllegalArgumentException(dir + ": shard " + plan.shard() + " is not complete: no result for "
                        + m.spec().label() + " seed " + m.seed());
            }
        }
        return new ShardResults(dir, plan, summaries, TournamentRunner.sorted(plan, rows), failures);
    }
}
