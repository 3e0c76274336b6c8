package org.smas.match.faults;

import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import java.util.function.BooleanSupplier;
import org.smas.match.launch.ChildProcess;
import org.smas.match.launch.Installation;
import org.smas.match.launch.MatchCommands;
import org.smas.match.launch.MatchConfig;
import org.smas.match.launch.MatchPorts;
import org.smas.match.launch.Ports;
import org.smas.match.launch.ProcessSupervisor;
import org.smas.report.Latency;
import org.smas.sim.ClockMode;
import org.smas.report.ReportJson;
import org.smas.report.SimReport;
import org.smas.transport.fault.FaultSpec;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;

/**
 * Plays real-time matches of the coached team under injected network faults and tabulates pass completion,
 * wins and response times per fault spec: the figures for "how much loss does the team stand".
 * {@code java -cp match/target/smas-match.jar org.smas.match.faults.FaultSweepMain --spec loss=0.1 --spec
 * loss=0.2 --seeds 1,2 --minutes 1} (the {@code scripts/faults-sweep} script).
 */
@Command(name = "faults-sweep", mixinStandardHelpOptions = true,
        description = "Real-time matches (coach + five RCS processes vs DMod) under injected faults.")
public final class FaultSweepMain implements Callable<Integer> {

    @Option(names = "--spec", paramLabel = "FAULTS", description = "a fault spec to play under (repeatable; "
            + "default: none, loss 0.05/0.1/0.2/0.3, delay=5ms,jitter=3ms)")
    List<String> specs = new ArrayList<>(List.of("none", "loss=0.05", "loss=0.1", "loss=0.2", "loss=0.3",
            "delay=5ms,jitter=3ms"));

    @Option(names = "--seeds", split = ",", description = "match seeds (default ${DEFAULT-VALUE})")
    List<Long> seeds = new ArrayList<>(List.of(1L, 2L));

    @Option(names = "--minutes", description = "simulated minutes per match (default ${DEFAULT-VALUE})")
    double minutes = 1;

    @Option(names = "--clock", description = "realtime or lockstep (default ${DEFAULT-VALUE}); lockstep plays the same "
            + "rules faster: a tick waits for every robot's answer, at most --lockstep-timeout-ms")
    String clock = "realtime";

    @Option(names = "--lockstep-timeout-ms", description = "lockstep: longest wait for the robots' answers "
            + "(default ${DEFAULT-VALUE}; a lost frame or action costs this much wall time)")
    int lockstepTimeoutMs = 5;

    @Option(names = "--answer-timeout-ms", description = "lockstep: longest RCS wait for the coach's answer "
            + "(default ${DEFAULT-VALUE})")
    int answerTimeoutMs = 5;

    @Option(names = "--out", paramLabel = "DIR", description = "logs and results (default ${DEFAULT-VALUE})")
    Path out = Path.of("target", "faults-sweep");

    public static void main(String[] args) {
        System.exit(new CommandLine(new FaultSweepMain()).execute(args));
    }

    /** One match's figures. */
    record Run(String spec, long seed, int west, int east, long passesStarted, long passesCompleted, double p50,
               double p90, double p99, long framesLost, long actionsLost) {
        double passRate() {
            return passesStarted == 0 ? Double.NaN : 100.0 * passesCompleted / passesStarted;
        }
    }

    @Override
    public Integer call() throws Exception {
        for (String s : specs) {
            FaultSpec.parse(s); // fail before anything starts
        }
        Installation install = Installation.locate();
        List<Run> runs = new ArrayList<>();
        for (String spec : specs) {
            for (long seed : seeds) {
                Path dir = out.resolve(spec.replaceAll("[^A-Za-z0-9.]+", "_") + "-seed" + seed).toAbsolutePath();
                Run r = play(install, spec, seed, dir);
                runs.add(r);
                System.out.println(line(r));
            }
        }
        System.out.println();
        System.out.println(clock + " clock, " + minutes + " min per match");
        System.out.println("spec                      matches  won  goals for-against  passes completed  "
                + "response p50/p90/p99 ms");
        for (String spec : specs) {
            List<Run> rs = runs.stream().filter(r -> r.spec().equals(spec)).toList();
            long won = rs.stream().filter(r -> r.west() > r.east()).count();
            long gf = rs.stream().mapToLong(Run::west).sum();
            long ga = rs.stream().mapToLong(Run::east).sum();
            long ps = rs.stream().mapToLong(Run::passesStarted).sum();
            long pc = rs.stream().mapToLong(Run::passesCompleted).sum();
            System.out.printf(Locale.ROOT, "%-25s %7d %4d %8d-%-8d %6d/%-4d %5.1f %%  %6.1f/%.1f/%.1f%n", spec,
                    rs.size(), won, gf, ga, pc, ps, ps == 0 ? Double.NaN : 100.0 * pc / ps,
                    rs.stream().mapToDouble(Run::p50).average().orElse(0),
                    rs.stream().mapToDouble(Run::p90).average().orElse(0),
                    rs.stream().mapToDouble(Run::p99).average().orElse(0));
        }
        Files.createDirectories(out);
        new ObjectMapper().writerWithDefaultPrettyPrinter().writeValue(out.resolve("sweep.json").toFile(), runs);
        System.out.println("results: " + out.resolve("sweep.json").toAbsolutePath());
        return 0;
    }

    private static String line(Run r) {
        return String.format(Locale.ROOT, "%s seed %d: %d-%d, passes %d/%d, response p50 %.1f p90 %.1f p99 %.1f ms, "
                        + "frames lost %d, actions lost %d", r.spec(), r.seed(), r.west(), r.east(), r.passesCompleted(),
                r.passesStarted(), r.p50(), r.p90(), r.p99(), r.framesLost(), r.actionsLost());
    }

    private Run play(Installation install, String spec, long seed, Path dir) throws Exception {
        Files.createDirectories(dir);
        ClockMode clockMode = ClockMode.parse(clock);
        boolean lockstep = clockMode == ClockMode.LOCKSTEP;
        MatchConfig config = new MatchConfig.Builder().noTimeout().seed(seed).minutes(minutes).clock(clockMode)
                .logDir(dir).lockstepTimeoutMs(lockstep ? lockstepTimeoutMs : null).failsafeMs(null)
                .answerTimeoutMs(lockstep ? answerTimeoutMs : null).build().withFaults(spec, seed);
        MatchPorts ports = MatchPorts.from(0);
        MatchCommands commands = new MatchCommands(install, config, ports);
        Path summary = dir.resolve("sim-summary.json");
        Files.deleteIfExists(summary);
        try (ProcessSupervisor sup = new ProcessSupervisor(dir, null, Duration.ofSeconds(5))) {
            ChildProcess simProcess = sup.start("sim", commands.sim(summary), dir.resolve("sim.log"));
            await(() -> Ports.udpBound(ports.vision()) && Ports.udpBound(ports.action()), simProcess);
            ChildProcess coachProcess = sup.start("coach", commands.coach(dir.resolve("coach-report.json")), dir.resolve("coach.log"));
            await(() -> Ports.tcpListening(ports.coach()), coachProcess);
            for (int i = 1; i <= MatchConfig.ROBOTS; i++) {
                sup.start("rcs-" + i, commands.rcs(i), dir.resolve("rcs-" + i + ".log"));
            }
            if (!simProcess.awaitExit(Duration.ofSeconds(Math.round(minutes * 60) + 120))) {
                throw new IllegalStateException("match " + spec + " seed " + seed + " did not end; logs in " + dir);
            }
        }
        SimReport s = ReportJson.read(summary, SimReport.class);
        Latency resp = s.responseMs();
        return new Run(spec, seed, s.score().west(), s.score().east(), s.passes().started(), s.passes().completed(),
                resp.p50(), resp.p90(), resp.p99(), s.faults().visionFrames().lost(), s.faults().actions().lost());
    }

    private static void await(BooleanSupplier ready, ChildProcess p) throws InterruptedException, IOException {
        long end = System.nanoTime() + Duration.ofSeconds(60).toNanos();
        while (!ready.getAsBoolean()) {
            if (!p.isAlive()) {
                throw new IOException(p.name() + " exited (log " + p.log() + ")");
            }
            if (System.nanoTime() > end) {
                throw new IOException(p.name() + " not ready within 60 s (log " + p.log() + ")");
            }
            Thread.sleep(20);
        }
    }
}
