package org.smas.match.passtest;

import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import org.smas.match.MatchEngineKind;
import org.smas.match.inproc.InProcessMatch;
import org.smas.match.launch.MatchConfig;
import org.smas.match.launch.MatchFailure;
import org.smas.match.launch.MatchResult;
import org.smas.report.PassRecord;
import org.smas.report.SimReport;
import org.smas.report.SituationResult;
import org.smas.sim.series.SituationFile;

/**
 * Plays {@link PassScenario}s through the real coach and RCS code on either engine: the simulator plays them as
 * one series of arranged situations ({@code smas sim --scenarios}), each until its pass ends, as judged by the
 * simulator's pass tracker, or until the carrier has had its chance. Both engines run the same words, so they
 * play the same series.
 */
public final class PassTest {
    /** The longest one scenario may last (the kick window plus a pass's 5 s limit fit well inside). */
    static final double SCENARIO_MINUTES = 0.25;
    /** Hang guard of the processes engine: a lockstep scenario takes well under a second of wall time. */
    private static final Duration TIMEOUT_PER_SCENARIO = Duration.ofSeconds(10);

    /** What one series gave: one record per scenario, the coach's count of planned passes, the wall time. */
    public record Run(List<ObjectNode> records, long planned, double wallSeconds) {
    }

    private PassTest() {
    }

    /** Plays the scenarios in order on {@code engine} with the coach options given. */
    public static Run play(List<PassScenario> scenarios, MatchEngineKind engine, List<String> coachArgs, Path workDir)
            throws MatchFailure, IOException, InterruptedException {
        Files.createDirectories(workDir);
        Path file = workDir.resolve("situations.json");
        Files.writeString(file, SituationFile.write(scenarios.stream().map(PassArrangement::of).toList()));
        long seed = scenarios.get(0).seed();
        MatchConfig config = MatchConfig.lockstep(seed, SCENARIO_MINUTES, workDir.resolve(engine.label()))
                .with(b -> b.coachArgs(coachArgs).situations(file)
                        .matchTimeout(Duration.ofSeconds(90)
                                .plus(TIMEOUT_PER_SCENARIO.multipliedBy(scenarios.size()))));
        // the words the processes would get, checked before anything starts (both engines run the same)
        InProcessMatch.check(config);
        MatchResult r = engine.runner().play(config);
        SimReport sim = r.report().sim();
        List<SituationResult> played = sim.situations() == null ? List.of() : sim.situations();
        if (played.size() != scenarios.size()) {
            throw new MatchFailure("sim", "the simulator played " + played.size() + " of " + scenarios.size()
                    + " scenarios");
        }
        List<ObjectNode> records = new ArrayList<>();
        for (int i = 0; i < scenarios.size(); i++) {
            records.add(record(scenarios.get(i), played.get(i), sim.tickMs() / 1000.0));
        }
        return new Run(records, r.report().passes().planned(), r.wallSeconds());
    }

    /** The scenario and how it went: the first pass the tracker closed, else why the situation ended. */
    static ObjectNode record(PassScenario sc, SituationResult played, double tickSeconds) {
        ObjectNode n = JsonNodeFactory.instance.objectNode();
        n.put("scenario", sc.number());
        n.put("ball_x", round(sc.ballX()));
        n.put("ball_y", round(sc.ballY()));
        n.put("length", round(sc.length()));
        n.put("bearing_deg", round(Math.toDegrees(sc.bearing())));
        n.put("opponents", sc.opponents().size());
        n.put("lane_distance", round(sc.laneDistance()));
        n.put("ticks", played.ticks());
        boolean kicked = !played.passes().isEmpty();
        n.put("kicked", kicked);
        if (kicked) {
            PassRecord pass = played.passes().get(0);
            n.put("outcome", pass.outcome());
            n.put("touched_by", pass.touchedBy());
            n.put("kick_s", round(pass.kickTick() * tickSeconds));
            n.put("travel_s", round((pass.endTick() - pass.kickTick()) * tickSeconds));
        } else {
            // no pass: the carrier's kick window passed, or (should it ever happen) the scenario's time limit
            n.put("outcome", played.end().equals("time_limit") ? "time_limit" : "not_kicked");
        }
        return n;
    }

    private static double round(double v) {
        return Math.round(v * 1000) / 1000.0;
    }
}
