package org.smas.match.experiments;

import com.fasterxml.jackson.databind.node.ObjectNode;

import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

/** Every summary the experiments produced, and the matches that failed. */
final class ExperimentData {
    /** Experiment 1: real-time match summary per coordination mode. */
    public final Map<String, ObjectNode> realtimeByMode = new LinkedHashMap<>();
    /** Experiments 2 and 3: the coached team (coach + five RCS processes) against DMod, one per seed. */
    public final List<ObjectNode> coached = new ArrayList<>();
    /** Experiment 3: the uncoached baseline (our behaviours inside the simulator) against DMod. */
    public final List<ObjectNode> baseline = new ArrayList<>();
    /** "what: message" of every match that could not be played. */
    public final List<String> failures = new ArrayList<>();
    /** The lockstep speed benchmark: 5-minute matches with the seven real processes. */
    public final List<ObjectNode> speed = new ArrayList<>();
    public double minutes;
    public String engine = "processes";
    public int jobs = 1;
    /** Wall time of experiments 2 and 3 together (both teams, all seeds). */
    public double teamWallSeconds;
    public double realtimeMinutes;
    public String commandLine = "";
}
