package org.smas.match.launch;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import org.smas.protocol.Side;

/** The command line of each process of a match (same JDK, the module's fat jar). */
public final class MatchCommands {
    static final String HOST = "127.0.0.1";

    private final Installation install;
    private final MatchConfig config;
    private final MatchPorts ports;
    private final Path secretFile;

    /** {@code install} may be null when only the options are wanted ({@link #simArgs} and the like). */
    public MatchCommands(Installation install, MatchConfig config, MatchPorts ports) {
        this(install, config, ports, null);
    }

    /** Every process reads the team secret from {@code secretFile} (null: unauthenticated). */
    public MatchCommands(Installation install, MatchConfig config, MatchPorts ports, Path secretFile) {
        this.install = install;
        this.config = config;
        this.ports = ports;
        this.secretFile = secretFile;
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

    /** The simulator: headless from the sim jar, with its control panel from the ui jar. */
    public List<String> sim(Path simSummary) {
        List<String> cmd = javaJar(config.processes().headless() ? "sim" : "ui", List.of());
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
            // the panel shows the match, which starts by itself once the five robots see the world
            add(cmd, "--start-when", Integer.toString(MatchConfig.ROBOTS));
        }
        add(cmd, "--seed", Long.toString(config.game().seed()));
        add(cmd, "--minutes", minutes(config.game().minutes()));
        add(cmd, "--clock", config.game().clock().label());
        add(cmd, "--west", config.west().kind().label());
        add(cmd, "--east", config.east().kind().label());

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
        addSecret(cmd);
        return cmd;
    }

    /** The coach writes its report to {@code report} when it stops. */
    public List<String> coach(Path report) {
        List<String> cmd = javaJar("coach", List.of());
        cmd.addAll(coachArgs());
        add(cmd, "--report", report.toString());
        return cmd;
    }

    /** The options of the coach of the coached side (what follows its jar on the command line). */
    public List<String> coachArgs() {
        List<String> cmd = new ArrayList<>();
        add(cmd, "--port", Integer.toString(ports.coach()));
        add(cmd, "--bind", HOST);
        add(cmd, "--vision", HOST + ":" + ports.vision());
        add(cmd, "--sim", HOST + ":" + ports.action());
        Side side = config.coachedSide();
        SideSetup team = config.side(side);
        add(cmd, "--team", side.name().toLowerCase(Locale.ROOT));
        add(cmd, "--mode", team.mode().label());
        addFaults(cmd);
        addSecret(cmd);
        cmd.addAll(team.coachArgs());
        return cmd;
    }

    public List<String> rcs(int number) {
        List<String> cmd = javaJar("rcs", config.processes().rcsJavaOpts());
        cmd.addAll(rcsArgs(number));
        return cmd;
    }

    /** The options of RCS number {@code number} (what follows its jar on the command line). */
    public List<String> rcsArgs(int number) {
        List<String> cmd = new ArrayList<>();
        add(cmd, "--coach", HOST + ":" + ports.coach());
        add(cmd, "--name", "rcs-" + number);
        add(cmd, "--bind", HOST);
        if (config.waits().answerTimeoutMs() != null) {
            add(cmd, "--answer-timeout-ms", config.waits().answerTimeoutMs().toString());
        }
        if (config.game().fclDir() != null) {
            add(cmd, "--fcl-dir", config.game().fclDir().toAbsolutePath().toString());
        }
        addSecret(cmd);
        return cmd;
    }

    private void addSecret(List<String> cmd) {
        if (secretFile != null) {
            add(cmd, "--secret-file", secretFile.toString());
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
