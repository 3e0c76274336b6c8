package org.smas.match.cli;

import java.util.ArrayList;
import java.util.List;
import picocli.CommandLine.Option;

/**
 * The coach's options that {@code smas match} and {@code smas tournament} pass through, as they appear on
 * {@code smas coach}'s own command line. The coach checks them (in-process before the match, the coach
 * process at its start); {@code --coach-arg} passes any other coach option.
 */
public final class CoachOptions {

    @Option(names = "--pass-policy", paramLabel = "design|smart|rated", description = "coach: which passes to plan")
    String passPolicy;

    @Option(names = "--pass-margin", paramLabel = "SECONDS", description = "coach, rated policy: seconds every "
            + "opponent must lose to the ball up to the catch")
    String passMargin;

    @Option(names = "--pass-line-up", paramLabel = "DEGREES", description = "coach, rated policy: largest angle "
            + "between the carrier's line to the ball and the pass")
    String passLineUp;

    @Option(names = "--goalie-swap", paramLabel = "design|safe|off", description = "coach: when the goalie may be "
            + "swapped (the coach's default: safe)")
    String goalieSwap;

    @Option(names = "--hysteresis", paramLabel = "RADII", description = "coach: goalie swap hysteresis in robot "
            + "radii (a large value turns swaps off)")
    String hysteresis;

    @Option(names = "--pass-timeout-frames", paramLabel = "N", description = "coach: a pass not ended after N "
            + "frames is called off")
    String passTimeoutFrames;

    @Option(names = "--pass-cooldown-frames", paramLabel = "N", description = "coach: frames after a pass before "
            + "the next may be planned")
    String passCooldownFrames;

    @Option(names = "--supporters", paramLabel = "N", description = "coach: teammates sent to open spots while we "
            + "have the ball, 0..3 (0 = no support play)")
    String supporters;

    @Option(names = "--formation", paramLabel = "design|sweeper|forward|adaptive", description = "coach: the "
            + "standing roles (the coach's default: adaptive, which plays forward — player 1 sweeper goal-side of the "
            + "ball and player 4 forward just ahead of it — and design while the opponents mark man to man; sweeper = "
            + "the sweeper with the design's center; design = the design's backup and center)")
    String formation;

    @Option(names = "--coach-arg", paramLabel = "ARG", description = "any other coach option, one word per use "
            + "(e.g. --coach-arg=--grace-ms --coach-arg=500)")
    List<String> extra = new ArrayList<>();

    /** The options as coach command-line words. */
    public List<String> args() {
        List<String> out = new ArrayList<>();
        add(out, "--pass-policy", passPolicy);
        add(out, "--pass-margin", passMargin);
        add(out, "--pass-line-up", passLineUp);
        add(out, "--goalie-swap", goalieSwap);
        add(out, "--hysteresis", hysteresis);
        add(out, "--pass-timeout-frames", passTimeoutFrames);
        add(out, "--pass-cooldown-frames", passCooldownFrames);
        add(out, "--supporters", supporters);
        add(out, "--formation", formation);
        out.addAll(extra);
        return out;
    }

    private static void add(List<String> out, String flag, String value) {
        if (value != null) {
            out.add(flag);
            out.add(value);
        }
    }
}
