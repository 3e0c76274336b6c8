package org.smas.sim.stats;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.SerializationFeature;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.smas.sim.MatchEngine;
import org.smas.sim.match.Goal;
import org.smas.sim.match.Match;
import org.smas.sim.net.ActionIntake;
import org.smas.sim.net.DropReason;

/** The JSON summary of a match ({@code --summary FILE}): score, goals, traffic, response times, passes. */
public final class MatchSummary {
    private static final ObjectMapper JSON = new ObjectMapper().enable(SerializationFeature.INDENT_OUTPUT);

    private MatchSummary() {
    }

    /** The summary of an ended (or ending) match as a JSON-ready tree. */
    public static Map<String, Object> of(MatchEngine engine) {
        Match match = engine.match();
        ActionIntake intake = engine.intake();
        Map<String, Object> m = new LinkedHashMap<>();
        m.put("seed", match.setup().seed());
        m.put("minutes", match.setup().minutes());
        m.put("tick_ms", match.setup().tickMs());
        m.put("clock", engine.settings().clock().label());
        m.put("west", match.setup().west().label());
        m.put("east", match.setup().east().label());
        Map<String, Object> score = new LinkedHashMap<>();
        score.put("west", match.scoreWest());
        score.put("east", match.scoreEast());
        m.put("score", score);
        m.put("ticks", match.tick());
        m.put("complete", match.finished());
        List<Map<String, Object>> goals = new ArrayList<>();
        for (Goal g : match.goals()) {
            Map<String, Object> gm = new LinkedHashMap<>();
            gm.put("tick", g.tick());
            gm.put("side", g.side().name().toLowerCase(java.util.Locale.ROOT));
            goals.add(gm);
        }
        m.put("goals", goals);
        m.put("frames_sent", engine.framesSent());
        m.put("send_failures", engine.sendFailures());
        m.put("actions_applied", intake.applied());
        Map<String, Object> dropped = new LinkedHashMap<>();
        for (DropReason r : DropReason.values()) {
            dropped.put(r.label(), intake.dropped(r));
        }
        m.put("actions_dropped", dropped);
        Map<String, Object> copies = new LinkedHashMap<>();
        copies.put("accepted", engine.instructions().accepted());
        copies.put("unknown_frame", engine.instructions().unknownFrame());
        m.put("instruction_copies", copies);
        m.put("speeds_clamped", intake.clamped());
        m.put("failsafe_stops", intake.failsafeStops());
        m.put("late_or_missing_actions", engine.lateOrMissing());
        m.put("lockstep_timeouts", engine.lockstepTimeouts());
        m.put("realtime_overruns", engine.realtimeOverruns());
        m.put("response_ms", engine.latency().responseMs());
        m.put("network_ms", engine.latency().networkMs());
        m.put("decision_ms", engine.latency().decisionMs());
        m.put("passes", engine.passes().summary());
        List<Map<String, Object>> passList = new ArrayList<>();
        for (PassTracker.Pass p : engine.passes().passes()) {
            passList.add(p.toMap());
        }
        m.put("pass_list", passList);
        if (engine.series() != null) {
            // a series: score, ticks and passes above are its last situation's; each one's outcome is here
            m.put("situations", engine.series().results());
        }
        double wall = engine.wallNanos() / 1e9;
        m.put("wall_seconds", wall);
        m.put("ticks_per_second", wall > 0 ? match.tick() / wall : 0.0);
        return m;
    }

    public static String toJson(Map<String, Object> summary) {
        try {
            return JSON.writeValueAsString(summary);
        } catch (IOException e) {
            throw new IllegalStateException("summary is not serialisable", e);
        }
    }

    public static void write(Path file, Map<String, Object> summary) throws IOException {
        Path parent = file.toAbsolutePath().getParent();
        if (parent != null) {
            Files.createDirectories(parent);
        }
        Files.writeString(file, toJson(summary) + "\n");
    }
}
