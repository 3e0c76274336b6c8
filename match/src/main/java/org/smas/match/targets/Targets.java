package org.smas.match.targets;

import org.smas.match.targets.Target.Direction;

/**
 * The project's targets, in one place for every report (docs/DESIGN.md §7): each beats a figure the design
 * published (13 ms per cycle at best, 85–88 % pass success, about 25 % more goals than DMod).
 */
public final class Targets {
    /** Response time per cycle, median, all seven processes on one machine in real time. */
    public static final Target RESPONSE_P50 = new Target("response p50", 0.5, " ms", Direction.AT_MOST);
    /** Response time per cycle, 99th percentile, as above. */
    public static final Target RESPONSE_P99 = new Target("response p99", 2, " ms", Direction.AT_MOST);
    /** Passes completed per pass kicked (the design: 85 % with one PC per RCS, about 88 % at best). */
    public static final Target PASS_SUCCESS = new Target("pass success", 90, " %", Direction.AT_LEAST);
    /** Goals for ÷ goals against DMod (the design: about 25 % more goals than DMod). */
    public static final Target GOAL_RATIO = new Target("goals for ÷ against", 1.25, "×", Direction.AT_LEAST);
    /** Share of the matches won against DMod. */
    public static final Target WINS = new Target("wins", 70, " % of matches", Direction.AT_LEAST);
    /** The coached team against the uncoached baseline on the same seeds: lower end of the 95 % CI of the mean goal difference. */
    public static final Target BETTER_THAN_BASELINE =
            new Target("goal difference over the baseline, 95 % CI low", 0, " goals", Direction.ABOVE);
    /** Lockstep matches with the seven real processes, times real time. */
    public static final Target PROCESS_SPEED = new Target("lockstep speed, seven processes", 20, "× real time",
            Direction.AT_LEAST);
    /** A coached match on the in-process engine on one core (thread CPU time), times real time. */
    public static final Target INPROC_SPEED = new Target("in-process speed on one core", 300, "× real time",
            Direction.AT_LEAST);

    private Targets() {
    }
}
