package org.smas.match.passtest;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.TreeMap;
import java.util.function.Function;

/**
 * The ball-passing tests' figures: success = completed to the intended receiver / kicked (the design's
 * 100 × (1 − failures / tests), over the passes that were made), overall, by pass length and by the nearest
 * opponent's distance from the lane, and the causes of failures (who intercepted, what else went wrong).
 */
final class PassTestReport {
    static final double[] LENGTH_BINS = {0.3, 0.5, 0.7, 0.9};
    static final double[] LANE_BINS = {0, 0.15, 0.3, 0.5, 10};
    private static final String COMPLETED = "completed";
    private static final String INTERCEPTED = "intercepted";

    private PassTestReport() {
    }

    static ObjectNode of(long seed, String engine, List<String> coachArgs, PassTest.Run run) {
        List<ObjectNode> records = run.records();
        ObjectNode out = JsonNodeFactory.instance.objectNode();
        out.put("seed", seed);
        out.put("engine", engine);
        ArrayNode args = out.putArray("coach_args");
        coachArgs.forEach(args::add);
        out.put("scenarios", records.size());
        out.put("planned", run.planned());
        Totals all = totals(records);
        out.put("kicked", all.kicked);
        out.put("completed", all.completed);
        out.set("success_pct", pct(all));
        Map<String, Long> byOutcome = new TreeMap<>();
        for (ObjectNode r : records) {
            byOutcome.merge(r.path("outcome").asText(), 1L, Long::sum);
        }
        byOutcome.forEach(out.putObject("outcomes")::put);
        out.set("failures", failures(records));
        out.set("by_length", bins(records, LENGTH_BINS, r -> r.path("length").asDouble()));
        out.set("by_lane_distance", bins(records, LANE_BINS, r -> r.path("lane_distance").asDouble()));
        out.put("wall_s", Math.round(run.wallSeconds() * 10) / 10.0);
        ArrayNode list = out.putArray("records");
        records.forEach(list::add);
        return out;
    }

    /** Every scenario that did not end in a completed pass, by cause; interceptions also by who. */
    private static ObjectNode failures(List<ObjectNode> records) {
        Map<String, Long> causes = new TreeMap<>();
        Map<String, Long> byRole = new TreeMap<>();
        Map<Integer, Long> byId = new TreeMap<>();
        for (ObjectNode r : records) {
            String outcome = r.path("outcome").asText();
            if (outcome.equals(COMPLETED)) {
                continue;
            }
            causes.merge(outcome, 1L, Long::sum);
            if (outcome.equals(INTERCEPTED)) {
                int by = r.path("touched_by").asInt();
                byRole.merge(by == PassArrangement.THEIR_GOALIE ? "goalie" : "field_player", 1L, Long::sum);
                byId.merge(by, 1L, Long::sum);
            }
        }
        ObjectNode f = JsonNodeFactory.instance.objectNode();
        causes.forEach(f::put);
        ObjectNode who = f.putObject("intercepted_by");
        byRole.forEach(who::put);
        ObjectNode ids = who.putObject("robot");
        byId.forEach((id, n) -> ids.put(Integer.toString(id), n));
        return f;
    }

    private record Totals(long kicked, long completed, long intercepted) {
    }

    private static Totals totals(List<? extends JsonNode> records) {
        long k = 0, c = 0, i = 0;
        for (JsonNode r : records) {
            if (r.path("kicked").asBoolean()) {
                k++;
                String outcome = r.path("outcome").asText();
                c += outcome.equals(COMPLETED) ? 1 : 0;
                i += outcome.equals(INTERCEPTED) ? 1 : 0;
            }
        }
        return new Totals(k, c, i);
    }

    private static JsonNode pct(Totals t) {
        return t.kicked == 0 ? JsonNodeFactory.instance.nullNode()
                : JsonNodeFactory.instance.numberNode(Math.round(1000.0 * t.completed / t.kicked) / 10.0);
    }

    private static ArrayNode bins(List<ObjectNode> records, double[] edges, Function<JsonNode, Double> value) {
        ArrayNode a = JsonNodeFactory.instance.arrayNode();
        for (int i = 0; i + 1 < edges.length; i++) {
            double lo = edges[i], hi = edges[i + 1];
            List<ObjectNode> in = records.stream().filter(r -> {
                double v = value.apply(r);
                return v >= lo && v < hi;
            }).toList();
            Totals t = totals(in);
            ObjectNode b = a.addObject();
            b.put("from", lo);
            b.put("to", hi);
            b.put("scenarios", in.size());
            b.put("kicked", t.kicked);
            b.put("completed", t.completed);
            b.put("intercepted", t.intercepted);
            b.set("success_pct", pct(t));
        }
        return a;
    }

    /** A few lines for the console: the same figures as the file. */
    static String human(ObjectNode r) {
        StringBuilder sb = new StringBuilder();
        sb.append(String.format(Locale.ROOT, "ball-passing tests (%s engine, %.1f s): %d scenarios, %d planned, "
                        + "%d kicked, %d completed: success %s %%%n", r.path("engine").asText(),
                r.path("wall_s").asDouble(), r.path("scenarios").asInt(), r.path("planned").asInt(),
                r.path("kicked").asInt(), r.path("completed").asInt(), r.path("success_pct").asText()));
        sb.append("  outcomes: ").append(r.path("outcomes")).append('\n');
        sb.append("  failures: ").append(r.path("failures")).append('\n');
        for (String key : List.of("by_length", "by_lane_distance")) {
            sb.append("  ").append(key.replace('_', ' ')).append(':');
            for (JsonNode b : r.path(key)) {
                sb.append(String.format(Locale.ROOT, "  [%.2f, %s) %d/%d %s %%", b.path("from").asDouble(),
                        b.path("to").asDouble() >= 10 ? "-" : String.format(Locale.ROOT, "%.2f",
                                b.path("to").asDouble()),
                        b.path("completed").asInt(), b.path("kicked").asInt(), b.path("success_pct").asText()));
            }
            sb.append('\n');
        }
        return sb.toString();
    }
}
