package org.smas.match.tournament;

import java.nio.file.Path;
import org.smas.match.cli.CoachOptions;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/**
 * The options that shape one team's matches: the coach's options (passed through to it), the coordination
 * mode, the rule files and the injected network faults. {@code smas tournament} takes them for every match,
 * and a {@code --compare} side may set its own (they override the common ones).
 */
public final class TeamOptions {

    @Option(names = "--mode", paramLabel = "synchronized|sequential", description = "coordination of the coached "
            + "team (default synchronized)")
    String mode;

    @Option(names = "--fcl-dir", paramLabel = "DIR", description = "fuzzy rule files for the simulator and the RCSs "
            + "(default: the bundled ones)")
    Path fclDir;

    @Option(names = "--faults", paramLabel = "SPEC", description = "inject network faults into vision frames, "
            + "robot actions and coach instructions, e.g. loss=0.2,delay=5ms,jitter=3ms (--engine inproc: loss and dup "
            + "only)")
    String faults;

    @Option(names = "--faults-seed", paramLabel = "N", description = "seed of the injected faults (default 1)")
    Long faultsSeed;

    @Mixin
    CoachOptions coach = new CoachOptions();

    /** True when any coach option was given. */
    boolean hasCoachOptions() {
        return !coach.args().isEmpty();
    }
}
