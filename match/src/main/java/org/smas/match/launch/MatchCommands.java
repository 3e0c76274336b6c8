package org.smas.match.launch;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.smas.sim.team.HostedTeams;
import org.smas.protocol.Side;

/** The command line of each process of a match (same JDK, the module's fat jar). */
public final class MatchCommands {
    static final String HOST = "127.0.0.1";
    private static final String SIM_MAIN = "org.smas.sim.SimMain";

    private final Installation install;
    private final MatchConfig config;
    private final MatchPorts ports;
    private final Path secretFile;
    /** The east team's own ports and secret file when two coached teams meet (else unused). */
    private final MatchPorts eastPorts;
    private final Path eastSecretFile;

    /** {@code install} may be null when only the options are wanted ({@link #simArgs} and the like). */
    public MatchCommands(Installation install, MatchConfig config, MatchPorts ports) {
        this(install, config, ports, null);
    }

    /** Every process reads the team secret from {@code secretFile} (null: unauthenticated). */
    public MatchCommands(Installation install, MatchConfig config, MatchPorts ports, Path secretFile) {
        this(install, config, ports, secretFile, config.coachedSides().size() == 2 ? ports.eastTeam() : null,
                secretFile);
    }

    /**
     * Two coached teams: the west team's processes use {@code ports} and {@code secretFile}, the east team's
     * {@code eastPorts} and {@code eastSecretFile}; the simulator serves each team on its own ports.
     */
    public MatchCommands(Installation install, MatchConfig config, MatchPorts ports, Path secretFile,
                         MatchPorts eastPorts, Path eastSecretFile) {
        this.install = install;
        this.config = config;
        this.ports = ports;
        this.secretFile = secretFile;
        this.eastPorts = eastPorts;
        this.eastSecretFile = eastSecretFile;
    }

    private boolean twoTeams() {
        return config.coachedSides().size() == 2;
    }

    private MatchPorts portsOf(Side side) {
        return twoTeams() && side == Side.EAST ? eastPorts : ports;
    }

    private Path secretOf(Side side) {
        return twoTeams() && side == Side.EAST ? eastSecretFile : secretFile;
    }

    private List<String> javaJar(String module, List<String> extraOpts) {
        List<String> cmd = new ArrayList<>();
        cmd.add(install.java().toString());
        List<String> userOpts = new ArrayList<>(config.processes().javaOpts());
        userOpts.addAll(extraOpts);
        cmd.addAll(JvmDefaults.notOverriddenBy(userOpts));
        cmd.addAll(userOpts);
        cmd.add("-Dsmas.root=" + install.root());
        cmd.add("-jar");
        cmd.add(install.jar(module).toString());
        return cmd;
    }

    /**
     * The simulator: headless from the sim jar, with its control panel from the ui jar; headless with a TeamBots
     * side from the teambots jar, which hosts it (the sim jar alone has no TeamBots).
     */
    public List<String> sim(Path simSummary) {
        List<String> cmd;
        if (config.processes().headless() && !config.teamBotsSides().isEmpty()) {
            cmd = javaJar("teambots", List.of());
            int jar = cmd.indexOf("-jar");
            cmd.set(jar, "-cp");
            cmd.add(SIM_MAIN);
        } else {
            cmd = javaJar(config.processes().headless() ? "sim" : "ui", List.of());
        }
        cmd.addAll(simArgs(simSummary));
        return cmd;
    }

    /** The simulator, also keeping its live status in {@code status}. */
    public List<String> sim(Path simSummary, Path status) {
        List<String> cmd = sim(simSummary);
        add(cmd, "--status", status.toString());
        return cmd;
    }

    /** The simulator's options (what follows its jar on the command line). */
    public List<String> simArgs(Path simSummary) {
        List<String> cmd = new ArrayList<>();
        if (config.processes().headless()) {
            cmd.add("--headless");
        } else {
            // the panel shows the match, which starts by itself once the five robots (ten: two teams) see the world
            int robots = MatchConfig.ROBOTS * Math.max(1, config.coachedSides().size());
            add(cmd, "--start-when", Integer.toString(robots));
        }
        add(cmd, "--seed", Long.toString(config.game().seed()));
        add(cmd, "--minutes", minutes(config.game().minutes()));
        add(cmd, "--clock", config.game().clock().label());
        add(cmd, "--west", simTeam(config.west()));
        add(cmd, "--east", simTeam(config.east()));
        if (!config.teamBotsSides().isEmpty()) {
            if (config.game().teamPath() != null) {
                add(cmd, "--team-path", absolutePath(config.game().teamPath()));
            }
            // the teams' console output: the same file of the match's log folder on either engine
            add(cmd, "--team-console",
                    config.outputs().logDir().resolve(HostedTeams.CONSOLE_LOG).toAbsolutePath().toString());
        }

        add(cmd, "--bind", HOST);
        add(cmd, "--vision-port", Integer.toString(ports.vision()));
        add(cmd, "--action-port", Integer.toString(ports.action()));
        add(cmd, "--summary", simSummary.toString());
        if (config.outputs().record() != null) {
            add(cmd, "--record", config.outputs().record().toAbsolutePath().toString());
        }
        if (config.waits().lockstepTimeoutMs() != null) {
            add(cmd, "--lockstep-timeout-ms", config.waits().lockstepTimeoutMs().toString());
        }
        if (config.waits().failsafeMs() != null) {
            add(cmd, "--failsafe-ms", config.waits().failsafeMs().toString());
        }
        if (config.game().fclDir() != null) {
            add(cmd, "--fcl-dir", config.game().fclDir().toAbsolutePath().toString());
        }
        if (config.game().situations() != null) {
            add(cmd, "--scenarios", config.game().situations().toAbsolutePath().toString());
        }
        addFaults(cmd);
        addSecret(cmd, secretFile);
        if (secretFile == null && !config.processes().headless()) {
            cmd.add("--no-secret"); // else the simulator with its panel would make a secret of its own
        }
        if (twoTeams()) {
            add(cmd, "--east-vision-port", Integer.toString(eastPorts.vision()));
            add(cmd, "--east-action-port", Integer.toString(eastPorts.action()));
            if (eastSecretFile != null) {
                add(cmd, "--east-secret-file", eastSecretFile.toString());
            }
        }
        return cmd;
    }

    /** The coach writes its report to {@code report} when it stops. */
    public List<String> coach(Path report) {
        return coach(config.coachedSide(), report);
    }

    /** The coach of {@code side}'s coached team; it writes its report to {@code report} when it stops. */
    public List<String> coach(Side side, Path report) {
        List<String> cmd = javaJar("coach", List.of());
        cmd.addAll(coachArgs(side));
        add(cmd, "--report", report.toString());
        return cmd;
    }

    /** The options of the coach of the coached side (what follows its jar on the command line). */
    public List<String> coachArgs() {
        return coachArgs(config.coachedSide());
    }

    /** The options of the coach of {@code side}'s coached team. */
    public List<String> coachArgs(Side side) {
        List<String> cmd = new ArrayList<>();
        MatchPorts p = portsOf(side);
        add(cmd, "--port", Integer.toString(p.coach()));
        add(cmd, "--bind", HOST);
        add(cmd, "--vision", HOST + ":" + p.vision());
        add(cmd, "--sim", HOST + ":" + p.action());
        SideSetup team = config.side(side);
        add(cmd, "--team", side.name().toLowerCase(Locale.ROOT));
        add(cmd, "--mode", team.mode().label());
        addFaults(cmd);
        addSecret(cmd, secretOf(side));
        cmd.addAll(team.coachArgs());
        return cmd;
    }

    public List<String> rcs(int number) {
        return rcs(config.coachedSide(), number);
    }

    /** RCS number {@code number} of {@code side}'s coached team. */
    public List<String> rcs(Side side, int number) {
        List<String> cmd = javaJar("rcs", config.processes().rcsJavaOpts());
        cmd.addAll(rcsArgs(side, number));
        return cmd;
    }

    /** The options of RCS number {@code number} (what follows its jar on the command line). */
    public List<String> rcsArgs(int number) {
        return rcsArgs(config.coachedSide(), number);
    }

    /** The options of RCS number {@code number} of {@code side}'s coached team. */
    public List<String> rcsArgs(Side side, int number) {
        List<String> cmd = new ArrayList<>();
        add(cmd, "--coach", HOST + ":" + portsOf(side).coach());
        add(cmd, "--name", processName(side, "rcs-" + number));
        add(cmd, "--bind", HOST);
        if (config.waits().answerTimeoutMs() != null) {
            add(cmd, "--answer-timeout-ms", config.waits().answerTimeoutMs().toString());
        }
        if (config.game().fclDir() != null) {
            add(cmd, "--fcl-dir", config.game().fclDir().toAbsolutePath().toString());
        }
        addSecret(cmd, secretOf(side));
        return cmd;
    }

    /**
     * A process's name: as given, or with {@code -east} for the east team's when two coached teams meet
     * ({@code rcs-3-east}, {@code coach-east}).
     */
    public String processName(Side side, String name) {
        return twoTeams() && side == Side.EAST ? name + "-east" : name;
    }

    private static void addSecret(List<String> cmd, Path file) {
        if (file != null) {
            add(cmd, "--secret-file", file.toString());
        }
    }

    /**
     * Faults are injected where each stream is handled once: the simulator on the frames it sends and the
     * actions it receives, the coach on its instructions. (An RCS injecting on its actions too would apply the
     * loss twice.) Each stream draws from its own generator derived from the seed.
     */
    private void addFaults(List<String> cmd) {
        if (config.network().faults() != null) {
            add(cmd, "--faults", config.network().faults());
            add(cmd, "--faults-seed", Long.toString(config.network().faultsSeed()));
        }
    }

    /** A side as the simulator takes it: a TeamBots team by name (the simulator hosts it), else its kind. */
    private static String simTeam(SideSetup side) {
        return side.isTeamBots() ? side.label() : side.kind().label();
    }

    /** Every entry of a path list made absolute, as a child process may run elsewhere. */
    static String absolutePath(String pathList) {
        List<String> out = new ArrayList<>();
        for (String part : pathList.split(java.io.File.pathSeparator)) {
            if (!part.isBlank()) {
                out.add(Path.of(part).toAbsolutePath().normalize().toString());
            }
        }
        return String.join(java.io.File.pathSeparator, out);
    }

    /** Whole minutes print as integers ("5"), parts as decimals ("0.5"). */
    static String minutes(double m) {
        if (m == Math.rint(m)) {
            return Long.toString((long) m);
        }
        return String.format(Locale.ROOT, "%s", m);
    }

    private static void add(List<String> cmd, String flag, String value) {
        cmd.add(flag);
        cmd.add(value);
    }
}
