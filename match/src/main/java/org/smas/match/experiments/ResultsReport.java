package org.smas.match.experiments;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ObjectNode;

import java.time.Instant;
import java.time.temporal.ChronoUnit;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.smas.match.targets.Target;
import org.smas.match.targets.Targets;

/**
 * docs/RESULTS.md: the machine, then one section per experiment with its table, the design's figures and the
 * targets, each judged met or missed from the figures ({@link Targets}).
 */
final class ResultsReport {
    private ResultsReport() {
    }

    public static String markdown(MachineInfo m, ExperimentData d) {
        StringBuilder b = new StringBuilder();
        b.append("# Results of the design's experiments\n\n");
        b.append("Written by `scripts/smas bench experiments").append(d.commandLine.isEmpty() ? "" : " " + d.commandLine)
                .append("` on ").append(Instant.now().truncatedTo(ChronoUnit.SECONDS)).append(".\n\n");
        b.append("| | |\n|---|---|\n");
        b.append("| machine | ").append(m.cores()).append(" cores, ").append(m.cpu()).append(", ").append(m.memory())
                .append(" memory, ").append(m.os()).append(" |\n");
        b.append("| JDK | ").append(m.jdk()).append(" |\n");
        b.append("| commit | `").append(m.commit()).append("` |\n");
        b.append("| load average when written (1 / 5 / 15 min) | ").append(m.load()).append(" |\n\n");
        b.append("Experiment 1 and the speed benchmark run the real processes on loopback: the simulator (headless),\n")
                .append("the coach and five RCS JVMs, all on this one machine. Experiments 2 and 3 run on the `")
                .append(d.engine).append("` engine\n(`inproc` plays the very same matches as the processes, byte for byte: ")
                .append("`EnginesAgreeSystemTest`),\n").append(d.jobs).append(" matches at a time. Pass outcomes are judged ")
                .append("by the simulator from ground truth (docs/PASSES.md).\n\n");
        if (!d.failures.isEmpty()) {
            b.append("**Matches that failed** (left out of the tables):\n\n");
            for (String f : d.failures) {
                b.append("- ").append(f).append('\n');
            }
            b.append('\n');
        }
        responseTime(b, d);
        passes(b, d);
        opponents(b, d);
        speed(b, d);
        b.append("## Re-running\n\n");
        b.append("```\nscripts/smas bench experiments [--seeds 100] [--minutes 10] [--realtime-minutes 1] [--engine inproc] [--jobs N] [--speed-matches 3]\n```\n\n");
        b.append("writes this file and the plots `docs/results-*.png`; every match summary goes to\n")
                .append("`target/experiments/` (one JSON file per match, with the per-process logs beside it).\n");
        return b.toString();
    }

    private static void responseTime(StringBuilder b, ExperimentData d) {
        b.append("## 1. Response time, real time, all seven processes on one machine\n\n");
        b.append(fmt("One %s-minute real-time match per coordination mode (seed as the first seed). Response time\n",
                num(d.realtimeMinutes)));
        b.append("= vision frame sent → action applied by the simulator, per robot and cycle; network = the part\n")
                .append("spent between processes (response − decision); decision = the RCS's own time.\n\n");
        b.append("| mode | cycles | response p50 | p90 | p99 | max | network p50 | p99 | decision p50 | p99 | late or missing |\n");
        b.append("|---|---|---|---|---|---|---|---|---|---|---|\n");
        for (Map.Entry<String, ObjectNode> e : d.realtimeByMode.entrySet()) {
            JsonNode s = e.getValue();
            JsonNode r = s.path("response_ms");
            JsonNode n = s.path("network_ms");
            JsonNode t = s.path("decision_ms");
            b.append(fmt("| %s | %d | %s | %s | %s | %s | %s | %s | %s | %s | %d |\n", e.getKey(),
                    r.path("count").asLong(), ms(r, "p50"), ms(r, "p90"), ms(r, "p99"), ms(r, "max"),
                    ms(n, "p50"), ms(n, "p99"), ms(t, "p50"), ms(t, "p99"),
                    s.path("late_or_missing_actions").asLong()));
        }
        b.append("\nTimes in ms. The design: more than 100 ms with all five RCSs on one PC, 13 ms at best with one PC\n")
                .append("per RCS (≈ 3.2 ms network, ≈ 9 ms decision), 40 ms the real-time limit. Target here:\n")
                .append(fmt("p50 %s, p99 %s.%n", Targets.RESPONSE_P50.text(), Targets.RESPONSE_P99.text()));
        for (Map.Entry<String, ObjectNode> e : d.realtimeByMode.entrySet()) {
            JsonNode r = e.getValue().path("response_ms");
            b.append(fmt("- %s: p50 %s ms — **%s**; p99 %s ms — **%s**.%n", e.getKey(), ms(r, "p50"),
                    Targets.RESPONSE_P50.verdict(r.path("p50").asDouble(Double.NaN)), ms(r, "p99"),
                    Targets.RESPONSE_P99.verdict(r.path("p99").asDouble(Double.NaN))));
        }
        b.append('\n');
        if (!d.realtimeByMode.isEmpty()) {
            b.append("![response time](results-latency.png)\n\n");
        }
    }

    private static void passes(StringBuilder b, ExperimentData d) {
        PassTotals t = PassTotals.of(d.coached);
        b.append("## 2. Pass success\n\n");
        b.append(fmt("All passes of the coached team in %d lockstep matches of %s minute(s) against DMod.\n\n",
                d.coached.size(), num(d.minutes)));
        b.append("| planned by the coach | kicked | completed | to another teammate | intercepted | lost | success |\n");
        b.append("|---|---|---|---|---|---|---|\n");
        b.append(fmt("| %d | %d | %d | %d | %d | %d | %s |\n\n", t.planned(), t.kicked(), t.completed(),
                t.completedTeammate(), t.intercepted(), t.lost(), pct(t.successPct())));
        b.append(fmt("Success = 100 × completed ÷ kicked = %s; kept by the team (intended receiver or another\n",
                pct(t.successPct())));
        b.append(fmt("teammate) %s. The design: 85 %% with one PC per RCS, about 88 %% at best. Success %s: %s.%n%n",
                pct(t.keptPct()), pct(t.successPct()), Targets.PASS_SUCCESS.judged(t.successPct())));
        if (t.kicked() > 0) {
            b.append("![pass outcomes](results-passes.png)\n\n");
        }
        b.append("| seed | score | planned | kicked | completed | other teammate | intercepted | lost | speed × real time |\n");
        b.append("|---|---|---|---|---|---|---|---|---|\n");
        for (JsonNode s : d.coached) {
            JsonNode p = s.path("passes");
            b.append(fmt("| %d | %d–%d | %d | %d | %d | %d | %d | %d | %.1f |\n", s.path("seed").asLong(),
                    s.path("score").path("west").asInt(), s.path("score").path("east").asInt(),
                    p.path("planned").asLong(), p.path("kicked").asLong(), p.path("completed").asLong(),
                    p.path("completed_teammate").asLong(), p.path("intercepted").asLong(), p.path("lost").asLong(),
                    s.path("speed_x").asDouble()));
        }
        b.append('\n');
    }

    private static void speed(StringBuilder b, ExperimentData d) {
        b.append("## 4. Speed\n\n");
        if (!d.speed.isEmpty()) {
            b.append("Lockstep with the seven real processes, 5-minute coached matches:\n\n");
            b.append("| seed | ticks | match wall s | × real time | response p50 ms | p99 ms |\n|---|---|---|---|---|---|\n");
            for (JsonNode s : d.speed) {
                b.append(fmt("| %d | %d | %.1f | %.1f | %.3f | %.3f |\n", s.path("seed").asLong(), s.path("ticks").asLong(),
                        s.path("match_wall_s").asDouble(), s.path("speed_x").asDouble(),
                        s.path("response_ms").path("p50").asDouble(), s.path("response_ms").path("p99").asDouble()));
            }
            double mean = meanSpeed(d.speed);
            b.append(fmt("%nMean %.1f× real time (%s).%n%n", mean, Targets.PROCESS_SPEED.judged(mean)));
        }
        if (!d.coached.isEmpty()) {
            double cpu = d.coached.stream().mapToDouble(x -> x.path("speed_x_cpu").asDouble()).average().orElse(0);
            b.append(fmt("Experiments 2 and 3 (%d + %d matches of %s minutes, %d at a time): %.0f s wall in all. "
                            + "A coached match on the %s engine: %.0f× real time on its thread's CPU time, %.0f× on "
                            + "the wall clock (mean over the coached matches; CPU time on one core: %s).%n%n",
                    d.coached.size(), d.baseline.size(), num(d.minutes), d.jobs, d.teamWallSeconds, d.engine, cpu,
                    meanSpeed(d.coached), Targets.INPROC_SPEED.judged(cpu)));
        }
    }

    private static void opponents(StringBuilder b, ExperimentData d) {
        TeamRecord coached = TeamRecord.of("coached (coach + 5 RCSs)", d.coached);
        TeamRecord baseline = TeamRecord.of("uncoached baseline (in the simulator)", d.baseline);
        b.append("## 3. Against the DMod-style team\n\n");
        b.append(fmt("%s-minute lockstep matches, the same seeds for both, west against DMod (east).\n\n",
                num(d.minutes)));
        b.append("| west team | matches | wins | draws | losses | goals for | goals against | for ÷ against | win % |\n");
        b.append("|---|---|---|---|---|---|---|---|---|\n");
        for (TeamRecord r : List.of(coached, baseline)) {
            b.append(fmt("| %s | %d | %d | %d | %d | %d | %d | %s | %.0f %% |\n", r.label(), r.matches(), r.wins(),
                    r.draws(), r.losses(), r.goalsFor(), r.goalsAgainst(), ratio(r.goalRatio()), r.winPct()));
        }
        double ciLow = paired(b, d);
        b.append("\nThe design: the coached team scored about 25 % more goals than DMod in most matches. Targets for the\n")
                .append("coached team:\n");
        boolean played = coached.matches() > 0;
        targetLine(b, "goals for ÷ against", ratio(coached.goalRatio()), Targets.GOAL_RATIO,
                played ? coached.goalRatio() : Double.NaN);
        targetLine(b, "wins", fmt("%.0f %%", coached.winPct()), Targets.WINS, played ? coached.winPct() : Double.NaN);
        targetLine(b, "clearly better than the baseline: 95 % CI of the paired goal difference, low end",
                Double.isNaN(ciLow) ? "–" : fmt("%+.2f", ciLow), Targets.BETTER_THAN_BASELINE, ciLow);
        b.append('\n');
        if (!d.coached.isEmpty() || !d.baseline.isEmpty()) {
            b.append("![goals per match](results-goals.png)\n\n");
        }
    }

    private static void targetLine(StringBuilder b, String what, String figure, Target target, double value) {
        b.append("- ").append(what).append(' ').append(figure).append(" — ").append(target.judged(value)).append('\n');
    }

    /**
     * Goal difference per match, coached − baseline on the same seed: Wilcoxon signed-rank and a bootstrap CI.
     * Returns the CI's low end (NaN with fewer than two pairs).
     */
    private static double paired(StringBuilder b, ExperimentData d) {
        Map<Long, Integer> base = new java.util.HashMap<>();
        for (JsonNode s : d.baseline) {
            base.put(s.path("seed").asLong(), gd(s));
        }
        List<Double> diffs = new java.util.ArrayList<>();
        for (JsonNode s : d.coached) {
            Integer bgd = base.get(s.path("seed").asLong());
            if (bgd != null) {
                diffs.add((double) (gd(s) - bgd));
            }
        }
        if (diffs.size() < 2) {
            return Double.NaN;
        }
        double[] v = diffs.stream().mapToDouble(Double::doubleValue).toArray();
        var w = org.smas.match.tournament.PairedComparison.wilcoxon(v);
        var ci = org.smas.match.tournament.PairedComparison.bootstrapMean(v, 10_000, 1, 0.95);
        b.append(fmt("%nPaired on the same %d seeds, goal difference per match (coached − baseline): mean %+.2f, "
                        + "95 %% bootstrap CI [%+.2f, %+.2f], Wilcoxon signed-rank p = %.4f (normal approximation, "
                        + "%d ties at zero).%n", v.length, org.smas.match.tournament.PairedComparison.mean(v), ci.low(),
                ci.high(), w.p(), w.zeros()));
        return ci.low();
    }

    private static int gd(JsonNode s) {
        return s.path("score").path("west").asInt() - s.path("score").path("east").asInt();
    }

    static double meanSpeed(List<? extends JsonNode> s) {
        return s.stream().mapToDouble(x -> x.path("speed_x").asDouble()).average().orElse(0);
    }

    private static String ms(JsonNode n, String p) {
        return fmt("%.3f", n.path(p).asDouble());
    }

    private static String pct(double v) {
        return Double.isNaN(v) ? "–" : fmt("%.1f %%", v);
    }

    private static String ratio(double v) {
        return Double.isInfinite(v) ? "∞" : fmt("%.2f", v);
    }

    private static String num(double v) {
        return v == Math.rint(v) ? Long.toString((long) v) : Double.toString(v);
    }

    private static String fmt(String f, Object... args) {
        return String.format(Locale.ROOT, f, args);
    }
}
