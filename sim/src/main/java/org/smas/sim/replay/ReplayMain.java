package org.smas.sim.replay;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.Callable;
import org.smas.protocol.ProtocolCodec;
import org.smas.sim.record.MatchLogReader;
import org.smas.sim.team.TeamRoster;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/**
 * {@code smas replay LOG}: re-simulates a recorded match headless and checks every frame. Exit 0 when
 * everything present in the log matches (a truncated tail is reported, not an error), 1 on a divergence,
 * 2 when the log cannot be read.
 */
@Command(name = "smas replay", mixinStandardHelpOptions = true,
        description = "Re-simulates a match log headless and verifies every frame and built-in action.")
public final class ReplayMain implements Callable<Integer> {

    @Parameters(index = "0", paramLabel = "LOG", description = "match log written by smas sim --record")
    private Path log;

    @Option(names = "--fcl-dir", paramLabel = "DIR",
            description = "fuzzy rule directory to use instead of the one named in the log")
    private Path fclDir;

    public static void main(String[] args) {
        System.exit(new CommandLine(new ReplayMain()).execute(args));
    }

    @Override
    public Integer call() throws Exception {
        if (!Files.isReadable(log)) {
            System.err.println("smas replay: cannot read " + log);
            return 2;
        }
        ReplayReport report;
        try (MatchLogReader reader = MatchLogReader.open(log)) {
            report = new ReplayVerifier(new ProtocolCodec(), TeamRoster::of).verify(reader, fclDir);
        } catch (IllegalArgumentException e) {
            System.err.println("smas replay: " + log + ": " + e.getMessage());
            return 2;
        }
        System.out.println(report.describe());
        return report.matches() ? 0 : 1;
    }
}
