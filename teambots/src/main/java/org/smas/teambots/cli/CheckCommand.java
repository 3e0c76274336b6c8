package org.smas.teambots.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import java.util.concurrent.Callable;
import org.smas.protocol.Side;
import org.smas.sim.play.TeamKind;
import org.smas.teambots.host.TeamBotsMatch;
import org.smas.teambots.host.TeamBotsTeam;
import org.smas.teambots.load.TeamPath;
import org.smas.teambots.load.TeamRefused;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/** {@code smas teambots check}: loads a team and plays a short headless match against a built-in team. */
@Command(name = "check", mixinStandardHelpOptions = true, sortOptions = false,
        description = {"Loads a TeamBots team (linkage verified first: every class and member it references must "
                + "exist in the team path, the TeamBots API or the JDK) and plays a short in-process match against "
                + "the DMod-style team, headless and as fast as it runs. Prints the score, the display strings, "
                + "how many steps threw, how many console lines the team wrote and the speed: simulated time over "
                + "the match thread's CPU time (one core) and over the wall clock. The team's console output goes "
                + "to --log, never to the terminal."},
        exitCodeListHeading = "%nExit codes:%n",
        exitCodeList = {"0:the team loaded and played", "1:the match could not be played",
                "2:bad command line, or the team was refused (missing class or member)"})
final class CheckCommand implements Callable<Integer> {

    @Option(names = "--team-path", required = true, paramLabel = "PATH[:PATH...]",
            description = "class folders and jars holding the team")
    String teamPath;

    @Parameters(paramLabel = "CLASS", description = "the team's control-system class (binary name, e.g. AIKHomoG)")
    String className;

    @Option(names = "--side", paramLabel = "west|east", description = "the team's side (default ${DEFAULT-VALUE})")
    String side = "west";

    @Option(names = "--opponent", paramLabel = "dmod|baseline", description = "the built-in team on the other side "
            + "(default ${DEFAULT-VALUE})")
    String opponent = "dmod";

    @Option(names = "--seconds", paramLabel = "S", description = "simulated seconds (default ${DEFAULT-VALUE})")
    double seconds = 30;

    @Option(names = "--seed", paramLabel = "N", description = "match seed (default ${DEFAULT-VALUE})")
    long seed = 1;

    @Option(names = "--record", paramLabel = "FILE", description = "write the match log (smas replay FILE verifies it)")
    Path record;

    @Option(names = "--log", paramLabel = "FILE", description = "write the team's console output here")
    Path log;

    @Spec
    CommandSpec spec;

    @Override
    public Integer call() throws IOException {
        PrintWriter err = spec.commandLine().getErr();
        Side s;
        TeamKind other;
        try {
            s = switch (side.trim().toLowerCase(Locale.ROOT)) {
                case "west" -> Side.WEST;
                case "east" -> Side.EAST;
                default -> throw new IllegalArgumentException("--side must be west or east, got '" + side + "'");
            };
            other = TeamKind.parse(opponent);
            if (other == TeamKind.REMOTE) {
                throw new IllegalArgumentException("--opponent must be dmod or baseline");
            }
            if (!(seconds > 0) || seconds > 3600) {
                throw new IllegalArgumentException("--seconds must be in (0, 3600], got " + seconds);
            }
        } catch (IllegalArgumentException e) {
            err.println("smas teambots check: " + e.getMessage());
            return 2;
        }
        try (TeamPath path = TeamPath.parse(teamPath)) {
            TeamBotsTeam team = TeamBotsTeam.load(path, className);
            TeamBotsMatch.Result r = new TeamBotsMatch(team, s, other, seed, seconds / 60).play(record);
            report(team, s, other, r);
            return 0;
        } catch (IllegalArgumentException e) {
            err.println("smas teambots check: " + e.getMessage());
            return 2;
        } catch (TeamRefused e) {
            err.println("smas teambots check: " + className + " refused before kick-off, missing:");
            e.missing().forEach(m -> err.println("  " + m));
            err.flush();
            return 2;
        }
    }

    private void report(TeamBotsTeam team, Side s, TeamKind other, TeamBotsMatch.Result r) throws IOException {
        PrintWriter out = spec.commandLine().getOut();
        String west = s == Side.WEST ? team.label() : other.label();
        String east = s == Side.EAST ? team.label() : other.label();
        out.printf(Locale.ROOT, "%s (west) %d - %d %s (east) after %.1f s (%d ticks), seed %d%n", west,
                r.scoreWest(), r.scoreEast(), east, r.simulatedSeconds(), r.ticks(), seed);
        out.println("display strings: " + String.join(" | ", r.displayStrings()));
        out.println("steps that threw: " + r.failures());
        out.println("console lines: " + r.console().size() + (log == null ? "" : " (in " + log + ")"));
        out.printf(Locale.ROOT, "speed: %.0fx real time on one core (%.3f s CPU), %.0fx by the wall clock "
                + "(%.3f s), including the team's start-up%n", r.speedUpPerCore(), r.cpuNanos() / 1e9, r.speedUp(),
                r.wallNanos() / 1e9);
        if (log != null) {
            Files.write(log, r.console(), StandardCharsets.UTF_8);
        }
        if (record != null) {
            out.println("record: " + record.toAbsolutePath());
        }
        out.flush();
    }
}
