package org.smas.match.summary;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.util.Collections;
import java.util.EnumMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import org.smas.match.launch.MatchConfig;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.Side;
import org.smas.report.CoachReport;
import org.smas.report.Latency;
import org.smas.report.PassRecord;
import org.smas.report.ReportJson;
import org.smas.report.SimReport;

/**
 * A match's report, as the launcher hands it to tournaments and experiments: what was played (seed, minutes,
 * clock, mode, teams), the simulator's report (ground truth: score, ticks, goals, frames, actions, response
 * times, pass outcomes), the coach's (passes planned, swaps, permits, decision times; null without a coach),
 * the wall time, and how it ran: the processes' exit codes, or the in-process engine's CPU time.
 * {@link #toJson()} is the {@code smas match --summary} file.
 *
 * @param coachBySide   each coached side's own coach's report (a side without a coach, or whose coach left no
 *                      report, is absent): its planned passes and goalie swaps; the summary's {@code coach} is the
 *                      first of them ({@link #coach()})
 * @param exitCodes     each process's exit code, in start order (empty in-process)
 * @param cpuSeconds    in-process: CPU time of the one thread that played; null for processes
 */
public record MatchReport(long seed, double minutes, String clock, String mode, String west, String east,
                          SimReport sim, Map<Side, CoachReport> coachBySide, double wallSeconds,
                          Map<String, Integer> exitCodes, Double cpuSeconds) {

    public MatchReport {
        coachBySide = Collections.unmodifiableMap(coachBySide.isEmpty() ? new EnumMap<>(Side.class)
                : new EnumMap<>(coachBySide));
        exitCodes = java.util.Collections.unmodifiableMap(new LinkedHashMap<>(exitCodes));
    }

    /** The report of a match played from {@code cfg} by at most one coached team; {@code coach} null when none. */
    public static MatchReport of(MatchConfig cfg, SimReport sim, CoachReport coach, double wallSeconds) {
        Side side = cfg.coachedSide();
        return of(cfg, sim, side == null || coach == null ? Map.of() : Map.of(side, coach), wallSeconds);
    }

    /** Likewise with each coached side's coach report (none for a coach that left none). */
    public static MatchReport ofCoaches(MatchConfig cfg, SimReport sim, Map<Side, CoachReport> coaches,
                                        double wallSeconds) {
        return of(cfg, sim, coaches, wallSeconds);
    }

    private static MatchReport of(MatchConfig cfg, SimReport sim, Map<Side, CoachReport> coachBySide,
                                  double wallSeconds) {
        return new MatchReport(cfg.game().seed(), cfg.game().minutes(), cfg.game().clock().label(),
                cfg.coached() != null ? cfg.coached().mode().label() : "none", cfg.west().label(), cfg.east().label(), sim,
                coachBySide, wallSeconds, Map.of(), null);
    }

    /** The coach's report the summary shows: the first coached side's (west when two play), null without one. */
    public CoachReport coach() {
        return coachBySide.isEmpty() ? null : coachBySide.values().iterator().next();
    }

    public MatchReport withExitCodes(Map<String, Integer> codes) {
        return new MatchReport(seed, minutes, clock, mode, west, east, sim, coachBySide, wallSeconds, codes,
                cpuSeconds);
    }

    public MatchReport playedInProcess(double cpu) {
        return new MatchReport(seed, minutes, clock, mode, west, east, sim, coachBySide, wallSeconds,
                exitCodes, cpu);
    }

    /**
     * Pass counts: planned from the coach, every outcome from the simulator's ground truth (the honest count:
     * {@code kicked} and the outcomes hold passes of at least 0.25 that ended; {@code shortPasses} and
     * {@code openAtEnd} are apart).
     */
    public record Passes(long planned, long kicked, long completed, long completedTeammate, long intercepted,
                         long lost, long shortPasses, long openAtEnd) {
        /** Completed over kicked in percent (2 decimals), null when no pass was kicked. */
        public Double successPct() {
            return kicked > 0 ? round(100.0 * completed / kicked, 2) : null;
        }
    }

    public Passes passes() {
        var p = sim.passes();
        CoachReport coach = coach();
        return new Passes(coach == null ? 0 : coach.passesPlanned(), p.started(), p.completed(),
                p.completedByOtherTeammate(), p.intercepted(), p.lost(), p.shortPasses(), p.openAtEnd());
    }

    /**
     * The passes of {@code side}'s team (by the passer), counted from the simulator's pass list as
     * {@link #passes()} counts them all; planned from the side's own coach's report (0 without one), open at the
     * end when the simulator's open pass is the side's.
     */
    public Passes passes(Side side) {
        long kicked = 0;
        long shortPasses = 0;
        Map<String, Long> ended = new java.util.HashMap<>();
        for (PassRecord p : sim.passList() == null ? List.<PassRecord>of() : sim.passList()) {
            if (ObjectIds.sideOf(p.passer()) != side) {
                continue;
            }
            if (p.shortPass()) {
                shortPasses++;
            } else {
                kicked++;
                ended.merge(p.outcome(), 1L, Long::sum);
            }
        }
        int openPasser = sim.passes().openPasser();
        long openAtEnd = openPasser != 0 && ObjectIds.sideOf(openPasser) == side ? 1 : 0;
        CoachReport own = coachBySide.get(side);
        return new Passes(own == null ? 0 : own.passesPlanned(), kicked, ended.getOrDefault("completed", 0L),
                ended.getOrDefault("completed_by_teammate", 0L), ended.getOrDefault("intercepted", 0L),
                ended.getOrDefault("out_of_play", 0L) + ended.getOrDefault("expired", 0L), shortPasses, openAtEnd);
    }

    /**
     * The simulator's own run time (it includes its wait for the robots to subscribe, but not the start-up of
     * the simulator's JVM).
     */
    public double matchWallSeconds() {
        return sim.wallSeconds();
    }

    /** Simulated time over the simulator's run time. */
    public double speedX() {
        return matchWallSeconds() > 0 ? round(sim.simulatedSeconds() / matchWallSeconds(), 2) : 0;
    }

    /** Simulated time over the playing thread's CPU time: the speed on one core (in-process only). */
    public double speedXCpu() {
        return cpuSeconds != null && cpuSeconds > 0 ? Math.round(sim.simulatedSeconds() / cpuSeconds * 10) / 10.0 : 0;
    }

    /** The simulator's keys that the summary shows at its top level; the rest goes under {@code sim}. */
    private static final List<String> SHOWN = List.of("seed", "minutes", "clock", "west", "east", "score", "ticks",
            "goals", "passes", "pass_list", "frames_sent", "actions_applied", "late_or_missing_actions",
            "actions_dropped", "response_ms", "network_ms", "decision_ms");

    /** The {@code smas match --summary} JSON (docs/… keys as ever). */
    public ObjectNode toJson() {
        JsonNodeFactory f = JsonNodeFactory.instance;
        ObjectNode simTree = ReportJson.asTree(sim);
        ObjectNode out = f.objectNode();
        out.put("seed", seed);
        out.put("minutes", minutes);
        out.put("clock", clock);
        out.put("mode", mode);
        out.put("west", west);
        out.put("east", east);
        out.set("score", simTree.get("score"));
        out.put("ticks", sim.ticks());
        out.set("goals", simTree.get("goals"));
        out.set("passes", passesJson(passes()));
        // each team's own, as "passes" counts both teams' when two coached teams meet
        ObjectNode bySide = out.putObject("passes_by_side");
        for (Side side : Side.values()) {
            bySide.set(side.name().toLowerCase(java.util.Locale.ROOT), passesJson(passes(side)));
        }
        // each pass kicked: kick and end tick, passer, receiver, length, travel, short, outcome, who touched it
        out.set("pass_list", simTree.get("pass_list"));
        out.put("frames_sent", sim.framesSent());
        out.put("actions_applied", sim.actionsApplied());
        out.put("late_or_missing_actions", sim.lateOrMissingActions());
        out.put("actions_dropped", sim.actionsDroppedTotal());
        out.set("actions_dropped_by_reason", simTree.get("actions_dropped"));
        out.set("response_ms", latency(sim.responseMs()));
        out.set("network_ms", latency(sim.networkMs()));
        out.set("decision_ms", latency(sim.decisionMs()));
        CoachReport coach = coach();
        if (coach != null) {
            out.set("coach", ReportJson.asTree(coach));
        }
        if (!coachBySide.isEmpty()) {
            // each coached team's own coach (two when two coached teams meet): planned passes, goalie swaps, …
            ObjectNode coaches = out.putObject("coach_by_side");
            coachBySide.forEach((side, report) -> coaches.set(side.name().toLowerCase(java.util.Locale.ROOT),
                    ReportJson.asTree(report)));
        }
        out.put("wall_s", round(wallSeconds, 3));
        out.put("match_wall_s", round(matchWallSeconds(), 3));
        out.put("speed_x", speedX());
        simTree.remove(SHOWN);
        out.set("sim", simTree);
        if (!exitCodes.isEmpty()) {
            ObjectNode exits = out.putObject("exit_codes");
            exitCodes.forEach(exits::put);
        }
        if (cpuSeconds != null) {
            out.put("engine", "inproc");
            out.put("match_cpu_s", Math.round(cpuSeconds * 1000) / 1000.0);
            out.put("speed_x_cpu", speedXCpu());
        }
        return out;
    }

    /** The match's passes ({@code passes}) or a side's ({@code passes_by_side}): the same keys. */
    private static ObjectNode passesJson(Passes p) {
        ObjectNode n = JsonNodeFactory.instance.objectNode();
        n.put("planned", p.planned());
        n.put("kicked", p.kicked());
        n.put("completed", p.completed());
        n.put("completed_teammate", p.completedTeammate());
        n.put("intercepted", p.intercepted());
        n.put("lost", p.lost());
        n.put("short", p.shortPasses());
        n.put("open_at_end", p.openAtEnd());
        Double pct = p.successPct();
        if (pct != null) {
            n.put("success_pct", pct);
        } else {
            n.putNull("success_pct");
        }
        return n;
    }

    private static JsonNode latency(Latency l) {
        ObjectNode n = JsonNodeFactory.instance.objectNode();
        if (!l.distribution().isEmpty()) {
            n.set("distribution", ReportJson.asTree(l.distribution()));
        }
        n.put("p50", l.p50());
        n.put("p90", l.p90());
        n.put("p99", l.p99());
        n.put("max", l.max());
        n.put("count", l.count());
        return n;
    }

    static double round(double v, int digits) {
        double s = Math.pow(10, digits);
        return Math.round(v * s) / s;
    }
}
