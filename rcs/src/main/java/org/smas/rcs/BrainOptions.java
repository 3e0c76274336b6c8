package org.smas.rcs;

import java.io.PrintStream;
import java.util.function.IntFunction;
import org.smas.protocol.ObjectIds;
import org.smas.rcs.hosted.HostedRobots;
import org.smas.rcs.hosted.TeamHost;
import picocli.CommandLine;
import picocli.CommandLine.Option;
import picocli.CommandLine.ParameterException;

/** {@code smas rcs --brain teambots:CLASS --team-path P --seed N}: the robot played by a hosted team's brain. */
final class BrainOptions {
    /** The simulator's tick: a hosted brain's {@code getTime()} is the frame's tick times this. */
    private static final int HOSTED_TICK_MS = 25;

    @Option(names = "--brain", paramLabel = "teambots:CLASS",
            description = {"Play the robot with a TeamBots team's control system (from --team-path) instead of ours:"
                    + " its permit and secret as ours; it decides every running frame at once, ignoring instructions.",
                "One JVM per robot: the team's static fields and messages stay within this robot."})
    String brain;

    @Option(names = "--team-path", paramLabel = "PATH[:PATH...]",
            description = "Folders and jars the --brain team loads its classes from.")
    String teamPath;

    @Option(names = "--seed", paramLabel = "N", defaultValue = "1",
            description = "With --brain: the match seed the team's Math.random() stream is drawn from, with the side"
                    + " and the robot id (default: ${DEFAULT-VALUE}).")
    long seed;

    /**
     * The {@code --brain} team, checked before anything starts (a refused team fails the command line, exit 2,
     * naming what it misses), as the host of the permit's robot; {@code null} for our own brain.
     */
    IntFunction<HostedRobots> host(CommandLine commandLine) {
        if (brain == null) {
            return null;
        }
        try {
            TeamHost.Spec team = TeamHost.Spec.parse(brain);
            if (team == null) {
                throw new IllegalArgumentException("a brain is KIND:CLASS, e.g. teambots:CLASS, not '" + brain + "'");
            }
            TeamHost host = TeamHost.of(team);
            host.check(team.className(), teamPath);
            PrintStream console = System.out;
            return id -> host.host(team.className(), teamPath, ObjectIds.sideOf(id), new int[] {id}, seed,
                    HOSTED_TICK_MS, line -> console.println("team console " + line));
        } catch (IllegalArgumentException e) {
            throw new ParameterException(commandLine, "--brain: " + e.getMessage());
        }
    }
}
