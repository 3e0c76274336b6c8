package org.smas.match.launch;

import org.smas.match.summary.JsonFiles;
import org.smas.match.summary.MatchReport;
import org.smas.report.CoachReport;
import org.smas.report.MatchStatus;
import org.smas.report.ReportJson;
import org.smas.report.SimReport;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.EnumMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.function.BooleanSupplier;
import java.util.function.Consumer;
import org.smas.protocol.Side;

/**
 * Plays one local match: the simulator, then the coach once the simulator's ports are bound, then five
 * RCS processes once the coach listens. The headless simulator starts the game when all five robots have
 * subscribed and exits at the end; the RCSs exit by themselves; the coach is then asked to stop and writes
 * its report. Any process that ends before its time stops the whole match.
 */
public final class MatchLauncher {
    private static final Duration READY_TIMEOUT = Duration.ofSeconds(45);
    private static final Duration AFTER_MATCH = Duration.ofSeconds(20);
    private static final Duration GRACE = Duration.ofSeconds(5);
    private static final Duration POLL = Duration.ofMillis(20);

    private final Installation install;
    private final Consumer<String> console;
    private final Consumer<MatchStatus> status;

    /** {@code console} receives progress lines (and, with {@code echo}, every process's output). */
    public MatchLauncher(Installation install, Consumer<String> console) {
        this(install, console, s -> { });
    }

    /** Also hands the simulator's live status to {@code status} about every second while the match runs. */
    public MatchLauncher(Installation install, Consumer<String> console, Consumer<MatchStatus> status) {
        this.install = install;
        this.console = console;
        this.status = status;
    }

    public MatchResult play(MatchConfig config) throws MatchFailure, IOException, InterruptedException {
        Path logDir = config.outputs().logDir().toAbsolutePath();
        Files.createDirectories(logDir);
        MatchPorts ports = MatchPorts.from(config.network().basePort());
        Path secretFile = config.network().secret().resolve(logDir);
        List<Side> coached = config.coachedSides();
        // two coached teams: the east team's processes get their own ports and (by default) their own secret
        MatchPorts eastPorts = coached.size() < 2 ? ports : ports.eastTeam();
        MatchCommands commands = new MatchCommands(install, config, ports, secretFile, eastPorts,
                coached.size() < 2 ? secretFile : config.network().secret().resolveEast(logDir, secretFile));
        Path simSummary = logDir.resolve("sim-summary.json");
        Map<Side, Path> coachFiles = new EnumMap<>(Side.class);
        for (Side side : coached) {
            coachFiles.put(side, logDir.resolve(commands.processName(side, "coach") + "-report.json"));
        }
        Files.deleteIfExists(simSummary);
        for (Path f : coachFiles.values()) {
            Files.deleteIfExists(f);
        }
        Path statusFile = logDir.resolve("sim-status.json");
        Files.deleteIfExists(statusFile);
        Files.deleteIfExists(logDir.resolve("commands.txt"));

        long t0 = System.nanoTime();
        long deadline = config.waits().matchTimeout() == null ? Long.MAX_VALUE : t0 + config.waits().matchTimeout().toNanos();
        try (ProcessSupervisor sup = new ProcessSupervisor(logDir, config.outputs().echo() ? console : null, GRACE)) {
            ChildProcess sim = sup.start("sim", commands.sim(simSummary, statusFile), logDir.resolve("sim.log"));
            List<ChildProcess> rcs = new ArrayList<>();
            Map<Side, ChildProcess> coaches = new EnumMap<>(Side.class);
            for (Side side : coached) {
                MatchPorts p = side == Side.EAST ? eastPorts : ports;
                awaitReady(sup, "sim", () -> Ports.udpBound(p.vision()) && Ports.udpBound(p.action()));
                String coachName = commands.processName(side, "coach");
                coaches.put(side, sup.start(coachName, commands.coach(side, coachFiles.get(side)),
                        logDir.resolve(coachName + ".log")));
                awaitReady(sup, coachName, () -> Ports.tcpListening(p.coach()));
                for (int i = 1; i <= MatchConfig.ROBOTS; i++) {
                    String name = commands.processName(side, "rcs-" + i);
                    rcs.add(sup.start(name, commands.rcs(side, i), logDir.resolve(name + ".log")));
                }
            }
            awaitMatchEnd(sup, sim, Set.copyOf(rcs), deadline, config.processes().headless() ? null : simSummary, statusFile);
            showStatus(statusFile);
            double wall = (System.nanoTime() - t0) / 1e9;
            awaitRobotsExit(sup, rcs);
            if (!coaches.isEmpty()) {
                sup.stop(List.copyOf(coaches.values()));
            }
            List<MatchResult.ProcessRecord> records = new ArrayList<>();
            for (ChildProcess c : sup.children()) {
                records.add(new MatchResult.ProcessRecord(c.name(), c.log(), c.isAlive() ? -1 : c.exitCode(),
                        c.forced()));
            }
            SimReport simReport = read("sim", simSummary, SimReport.class);
            // a coach that was killed, or crashed, wrote no report; with two coached teams the summary has the west's
            Map<Side, CoachReport> coachReports = new EnumMap<>(Side.class);
            for (Side side : coached) {
                Path coachFile = coachFiles.get(side);
                if (Files.isRegularFile(coachFile)) {
                    coachReports.put(side, read(commands.processName(side, "coach"), coachFile, CoachReport.class));
                }
            }
            Map<String, Integer> exits = new LinkedHashMap<>();
            for (MatchResult.ProcessRecord p : records) {
                exits.put(p.name(), p.exitCode());
            }
            MatchReport report = MatchReport.ofCoaches(config, simReport, coachReports, wall).withExitCodes(exits);
            if (config.outputs().summary() != null) {
                JsonFiles.write(config.outputs().summary(), report.toJson());
            }
            if (!config.processes().headless() && sim.isAlive()) {
                // the panel shows the match summary until its window is closed
                console.accept("smas match: the match is over; close the control panel to finish");
                sim.awaitExit(Duration.ofDays(1));
            }
            return new MatchResult(report, records, logDir, wall);
        }
    }

    private static <T> T read(String process, Path file, Class<T> type) throws MatchFailure {
        try {
            return ReportJson.read(file, type);
        } catch (IOException e) {
            throw new MatchFailure(process, process + " left no readable report " + file + ": " + e.getMessage());
        }
    }

    /** Waits until {@code ready} holds; fails when any process ends first or it takes too long. */
    private static void awaitReady(ProcessSupervisor sup, String who, BooleanSupplier ready)
            throws MatchFailure, InterruptedException {
        long end = System.nanoTime() + READY_TIMEOUT.toNanos();
        while (!ready.getAsBoolean()) {
            ChildProcess ended = sup.nextExit(POLL);
            if (ended != null) {
                throw died(ended, "before " + who + " was ready");
            }
            if (System.nanoTime() > end) {
                throw new MatchFailure(who, who + " was not ready within " + READY_TIMEOUT.toSeconds() + " s");
            }
        }
    }

    /**
     * Waits for the simulator to end the match. A robot may exit (code 0) a moment before the simulator does,
     * as soon as it has seen the frame that ends the game; the simulator must then follow within
     * {@link #AFTER_MATCH}. Any other exit fails the match. With the control panel the simulator stays up after
     * the match (its window shows the summary): then the summary file it writes at the end marks the end.
     */
    private void awaitMatchEnd(ProcessSupervisor sup, ChildProcess sim, Set<ChildProcess> robots, long deadline,
                               Path endMark, Path statusFile) throws MatchFailure, InterruptedException {
        ChildProcess firstDone = null;
        long simDue = Long.MAX_VALUE;
        while (true) {
            showStatus(statusFile);
            long now = System.nanoTime();
            if (now - deadline >= 0) {
                throw new MatchFailure("sim", "the match did not end within its time-out");
            }
            if (endMark != null && Files.exists(endMark)) {
                return;
            }
            if (now - simDue >= 0) {
                throw new MatchFailure(firstDone.name(), firstDone.name() + " exited before the match ended (log: "
                        + firstDone.log() + ")");
            }
            long left = Math.min(Math.min(deadline - now, simDue - now), Duration.ofSeconds(1).toNanos());
            ChildProcess ended = sup.nextExit(Duration.ofNanos(left));
            if (ended == null) {
                continue;
            }
            if (ended == sim) {
                sim.awaitExit(GRACE);
                if (sim.exitCode() != 0) {
                    throw new MatchFailure("sim", "sim exited with code " + sim.exitCode() + " (log: " + sim.log() + ")");
                }
                return;
            }
            if (robots.contains(ended) && ended.exitCode() == 0) {
                if (firstDone == null) {
                    firstDone = ended;
                    simDue = System.nanoTime() + AFTER_MATCH.toNanos();
                }
                continue;
            }
            throw died(ended, "before the match ended");
        }
    }

    /** Hands on the simulator's latest status, when it has written one. */
    private void showStatus(Path statusFile) {
        if (!Files.isRegularFile(statusFile)) {
            return;
        }
        try {
            status.accept(ReportJson.read(statusFile, MatchStatus.class));
        } catch (IOException e) {
            // the simulator writes the file anew every second; the next read will do
        }
    }

    private static void awaitRobotsExit(ProcessSupervisor sup, List<ChildProcess> rcs)
            throws MatchFailure, InterruptedException {
        long end = System.nanoTime() + AFTER_MATCH.toNanos();
        for (ChildProcess r : rcs) {
            long left = Math.max(1, end - System.nanoTime());
            if (!r.awaitExit(Duration.ofNanos(left))) {
                throw new MatchFailure(r.name(), r.name() + " did not exit within " + AFTER_MATCH.toSeconds()
                        + " s after the match ended (log: " + r.log() + ")");
            }
            if (r.exitCode() != 0) {
                throw new MatchFailure(r.name(), r.name() + " exited with code " + r.exitCode() + " (log: " + r.log() + ")");
            }
        }
    }

    private static MatchFailure died(ChildProcess p, String when) throws InterruptedException {
        p.awaitExit(GRACE);
        return new MatchFailure(p.name(), p.name() + " exited with code " + p.exitCode() + " " + when
                + " (log: " + p.log() + ")");
    }
}
