package org.smas.rcs;

import java.io.PrintStream;
import java.net.InetAddress;
import java.net.UnknownHostException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.concurrent.Callable;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.atomic.AtomicBoolean;

import java.util.function.IntFunction;
import org.smas.protocol.Endpoint;
import org.smas.rcs.hosted.HostedRobots;
import org.smas.rcs.behaviour.FuzzyRules;
import org.smas.transport.fault.FaultSpec;
import picocli.CommandLine;
import picocli.CommandLine.Command;
import picocli.CommandLine.Option;
import picocli.CommandLine.ParameterException;
import picocli.CommandLine.Spec;

/**
 * {@code smas rcs --coach HOST:PORT}: one robot control system. Everything else (robot id, vision and
 * simulator endpoints, coordination mode) comes with the control permit.
 */
@Command(name = "smas rcs", mixinStandardHelpOptions = true, version = "smas rcs 0.1.0",
        description = {"Robot control system: asks the coach for a control permit, subscribes to vision and plays one"
                + " robot until the match ends. Decision-time statistics are printed on exit."})
public final class RcsMain implements Callable<Integer> {

    @Spec
    private CommandLine.Model.CommandSpec spec;

    @Option(names = "--coach", required = true, paramLabel = "HOST:PORT", converter = EndpointConverter.class,
            description = "The coach's permit server.")
    private Endpoint coach;

    @Option(names = "--fcl-dir", paramLabel = "DIR",
            description = "Directory with edited rule files (avoidCollision.fcl, ballPassing.fcl); missing files come"
                    + " from the bundled set.")
    private Path fclDir;

    @Option(names = "--bind", paramLabel = "HOST", defaultValue = "0.0.0.0",
            description = "Local address of the UDP socket for vision and actions (default: ${DEFAULT-VALUE}).")
    private String bind;

    @Option(names = "--name", paramLabel = "NAME", description = "Display name shown by the coach.")
    private String name;

    @Option(names = "--secret", paramLabel = "SECRET", description = "Team secret, when the coach asks for one "
            + "(at least 8 characters; it never travels: the permit is won by challenge-response, only frames signed "
            + "for the simulator's session are taken, and every action is signed with the permit's key for it).")
    private String secret;

    @Option(names = "--secret-file", paramLabel = "FILE", description = "Read the team secret from the first line of FILE.")
    private java.nio.file.Path secretFile;

    @Option(names = "--faults", paramLabel = "SPEC", description = "Inject faults into the actions sent, e.g."
            + " loss=0.2,delay=5ms,jitter=3ms,dup=0.01,reorder=0.01 (default: none).")
    private String faults;

    @Option(names = "--faults-seed", paramLabel = "N", defaultValue = "1",
            description = "Seed of the injected faults (default: ${DEFAULT-VALUE}).")
    private long faultsSeed;

    @Option(names = "--answer-timeout-ms", paramLabel = "MS", defaultValue = "200",
            description = "Lockstep: how long a frame waits for the coach's answer before it is decided anyway"
                    + " (default: ${DEFAULT-VALUE}).")
    private long answerTimeoutMs;

    @Option(names = "--vision-multicast", paramLabel = "GROUP:PORT", converter = EndpointConverter.class,
            description = "Take vision frames from this multicast group (the simulator's --multicast) instead of "
                    + "subscribing; only frames sent from the vision endpoint the permit names are taken.")
    private Endpoint visionMulticast;

    @Option(names = "--interface", paramLabel = "NAME",
            description = "Network interface to join --vision-multicast on (default: the system's choice).")
    private String interfaceName;

    @Option(names = "--robot", paramLabel = "ID", defaultValue = "0",
            description = "Ask the coach for this robot id (6-15; e.g. the one a killed RCS had, which the coach keeps "
                    + "reserved for its host for a while); 0 = any free robot (default).")
    private int robot;

    @CommandLine.Mixin
    private BrainOptions brainOptions = new BrainOptions();

    public static void main(String[] args) {
        System.exit(run(args));
    }

    /** Runs the command line; returns the exit code (picocli: 2 for bad usage). */
    public static int run(String... args) {
        return new CommandLine(new RcsMain()).execute(args);
    }

    @Override
    public Integer call() throws Exception {
        FuzzyRules rules = loadRules();
        checkBind();
        RcsConfig config = RcsConfig.defaults(coach).withBindHost(bind).withName(name != null ? name : defaultName())
                .withSecret(teamSecret()).withFclDir(fclDir).withAnswerTimeout(java.time.Duration.ofMillis(answerTimeoutMs))
                .withFaults(faultSpec(), faultsSeed);
        if (robot != 0 && (robot < 6 || robot > 15)) {
            throw new ParameterException(spec.commandLine(), "--robot must be 0 or a robot id 6..15, got " + robot);
        }
        // one thread serves the coach link, the vision port and the action port, and decides on it
        org.smas.transport.EventLoops.shareOneLoop();
        IntFunction<HostedRobots> host = brainOptions.host(spec.commandLine());
        RobotControl rcs = RobotControl.start(config, rules, multicast(), robot, host);
        AtomicBoolean printed = new AtomicBoolean();
        PrintStream out = System.out;
        Thread hook = new Thread(() -> {
            rcs.close();
            summary(rcs, printed, out);
        }, "rcs-shutdown");
        Runtime.getRuntime().addShutdownHook(hook);
        int code;
        try {
            code = rcs.finished().get();
        } catch (ExecutionException e) {
            code = 1;
        }
        rcs.close();
        summary(rcs, printed, out);
        try {
            Runtime.getRuntime().removeShutdownHook(hook);
        } catch (IllegalStateException e) {
            // already shutting down
        }
        return code;
    }

    private static void summary(RobotControl rcs, AtomicBoolean printed, PrintStream out) {
        if (printed.compareAndSet(false, true)) {
            rcs.stats().print(out, rcs.label());
            out.printf("%s: frames refused (not from the vision endpoint) %d; under the secret %s%n", rcs.label(),
                    rcs.framesRefused(), rcs.framesRefusedByCause());
            out.flush();
        }
    }

    private FuzzyRules loadRules() {
        if (fclDir == null) {
            return FuzzyRules.bundled();
        }
        if (!Files.isDirectory(fclDir)) {
            throw new ParameterException(spec.commandLine(), "--fcl-dir: not a directory: " + fclDir);
        }
        try {
            return FuzzyRules.fromDirectory(fclDir);
        } catch (IllegalArgumentException e) {
            throw new ParameterException(spec.commandLine(), "--fcl-dir: " + e.getMessage());
        }
    }

    private RobotControl.VisionMulticast multicast() {
        if (visionMulticast == null) {
            if (interfaceName != null) {
                throw new ParameterException(spec.commandLine(), "--interface needs --vision-multicast");
            }
            return null;
        }
        InetAddress group;
        try {
            group = InetAddress.getByName(visionMulticast.host());
        } catch (UnknownHostException e) {
            throw new ParameterException(spec.commandLine(), "--vision-multicast: unknown host '"
                    + visionMulticast.host() + "'");
        }
        if (!group.isMulticastAddress()) {
            throw new ParameterException(spec.commandLine(), "--vision-multicast: not a multicast address: "
                    + visionMulticast.host());
        }
        java.net.NetworkInterface nic = null;
        if (interfaceName != null) {
            try {
                nic = java.net.NetworkInterface.getByName(interfaceName);
            } catch (java.net.SocketException e) {
                nic = null;
            }
            if (nic == null) {
                throw new ParameterException(spec.commandLine(), "--interface: no network interface '"
                        + interfaceName + "'");
            }
        }
        return new RobotControl.VisionMulticast(group, visionMulticast.port(), nic);
    }

    private String teamSecret() {
        try {
            org.smas.auth.TeamSecret s = org.smas.auth.TeamSecret.fromOptions(secret, secretFile);
            return s == null ? null : s.text();
        } catch (IllegalArgumentException e) {
            throw new ParameterException(spec.commandLine(), e.getMessage());
        }
    }

    private FaultSpec faultSpec() {
        try {
            return FaultSpec.parse(faults);
        } catch (IllegalArgumentException e) {
            throw new ParameterException(spec.commandLine(), "--faults: " + e.getMessage());
        }
    }

    private void checkBind() {
        try {
            InetAddress.getByName(bind);
        } catch (UnknownHostException e) {
            throw new ParameterException(spec.commandLine(), "--bind: unknown host '" + bind + "'");
        }
    }

    private static String defaultName() {
        return "rcs-" + ProcessHandle.current().pid();
    }

    /** {@code HOST:PORT} with a clear message. */
    static final class EndpointConverter implements CommandLine.ITypeConverter<Endpoint> {
        @Override
        public Endpoint convert(String value) {
            try {
                Endpoint e = Endpoint.parse(value);
                if (e.port() == 0) {
                    throw new CommandLine.TypeConversionException("port 0 is not a coach port: '" + value + "'");
                }
                return e;
            } catch (IllegalArgumentException e) {
                throw new CommandLine.TypeConversionException(e.getMessage());
            }
        }
    }
}
