package org.smas.match.passtest;

import com.fasterxml.jackson.databind.node.ObjectNode;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.Callable;
import org.smas.match.MatchEngineKind;
import org.smas.match.cli.CoachOptions;
import org.smas.match.launch.MatchFailure;
import org.smas.match.summary.JsonFiles;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/** {@code smas passtest}: the design's ball-passing tests, played through the real coach and RCS code. */
@Command(name = "smas passtest", mixinStandardHelpOptions = true, sortOptions = false,
        description = {"Seeded random pass situations: our carrier behind the ball, a receiver ahead, one to three "
                + "DMod-style opponents at random distances from the lane and their goalie in its goal, everyone "
                + "else parked. The simulator plays them one after another (smas sim --scenarios), each through "
                + "the real coach and RCS code until the pass ends, judged by the simulator's pass tracker, or "
                + "until the carrier has had 6 s to kick; coach and robots start each one afresh.",
                "Success = passes completed to the intended receiver / passes kicked; reported overall, by pass "
                        + "length and by the nearest opponent's distance from the lane, with the causes of "
                        + "failures. Both engines play the same scenarios the same way.",
                "The coached team plays west and the DMod-style team east: the situations are arranged on the field "
                        + "that way, so passtest takes no --west or --east."},
        exitCodeListHeading = "%nExit codes:%n",
        exitCodeList = {"0:all scenarios played", "1:the scenarios could not be played", "2:bad command line"})
public final class PassTestMain implements Callable<Integer> {

    @Option(names = "--scenarios", paramLabel = "N", description = "how many (default ${DEFAULT-VALUE})")
    int scenarios = 200;

    @Option(names = "--seed", paramLabel = "S", description = "seed of the series (default ${DEFAULT-VALUE})")
    long seed = 1;

    @Option(names = "--out", paramLabel = "DIR", description = "write DIR/passtest.json (default: print only)")
    Path out;

    @Option(names = "--engine", paramLabel = "inproc|processes", converter = MatchEngineKind.Converter.class,
            description = "inproc: all in this JVM (default); processes: the simulator, the coach and five RCS "
                    + "JVMs on loopback, as smas match starts them")
    MatchEngineKind engine = MatchEngineKind.INPROC;

    @CommandLine.Mixin
    CoachOptions coachOptions = new CoachOptions();

    public static void main(String[] args) {
        System.setProperty("java.awt.headless", "true");
        System.exit(new CommandLine(new PassTestMain()).execute(args));
    }

    @Override
    public Integer call() throws Exception {
        if (scenarios < 1) {
            System.err.println("smas passtest: --scenarios must be at least 1");
            return 2;
        }
        List<PassScenario> series = new ArrayList<>();
        for (int i = 1; i <= scenarios; i++) {
            series.add(PassScenario.generate(seed, i));
        }
        Path work = Files.createTempDirectory("smas-passtest-");
        PassTest.Run run;
        try {
            run = PassTest.play(series, engine, coachOptions.args(), work);
        } catch (IllegalArgumentException e) {
            System.err.println("smas passtest: " + e.getMessage());
            return 2;
        } catch (MatchFailure e) {
            System.err.println("smas passtest: the scenarios could not be played: " + e.getMessage()
                    + " (logs: " + work + ")");
            return 1;
        }
        ObjectNode report = PassTestReport.of(seed, engine.label(), coachOptions.args(), run);
        System.out.print(PassTestReport.human(report));
        if (out != null) {
            Files.createDirectories(out);
            JsonFiles.write(out.resolve("passtest.json"), report);
            System.out.println("results: " + out.resolve("passtest.json").toAbsolutePath());
        }
        return 0;
    }
}
