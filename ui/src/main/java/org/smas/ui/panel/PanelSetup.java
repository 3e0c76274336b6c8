package org.smas.ui.panel;

import java.net.InetAddress;
import java.net.UnknownHostException;
import java.nio.file.Path;
import java.util.Objects;
import java.util.function.Supplier;
import org.smas.auth.TeamSecret;
import org.smas.coach.CoachConfig;
import org.smas.protocol.Endpoint;
import org.smas.protocol.Side;
import org.smas.sim.MatchEngine;
import org.smas.sim.SimConfig;
import org.smas.sim.Simulator;
import org.smas.transport.TransportStats;

/**
 * What the control panel works with: the engine it shows and drives, and where the coach it starts finds the
 * simulator.
 *
 * @param engine        the match
 * @param bind          the simulator's bind address (the coach listens on the same)
 * @param vision        the vision system's subscription endpoint, as the coach reaches it
 * @param actions       the simulator's action endpoint
 * @param coachPort     TCP port of the coach's permit server (0 = any free port)
 * @param coachedSide   the side whose robots the coach grants permits for
 * @param log           the match log ({@code --record}), or {@code null}
 * @param actionTraffic counters of the action port, or {@code null} when unknown
 * @param keyFile       the team secret's key file the simulator authenticates with, handed to the coach it starts
 *                      and shown to the user for the robots ({@code --secret-file}); {@code null}: unauthenticated
 */
record PanelSetup(MatchEngine engine, String bind, Endpoint vision, Endpoint actions, int coachPort,
                         Side coachedSide, Path log, Supplier<TransportStats> actionTraffic, Path keyFile) {

    public PanelSetup {
        Objects.requireNonNull(engine, "engine");
        Objects.requireNonNull(bind, "bind");
        Objects.requireNonNull(vision, "vision");
        Objects.requireNonNull(actions, "actions");
        Objects.requireNonNull(coachedSide, "coachedSide");
    }

    /**
     * For a simulator that is open (its ports bound), with the coach on {@code coachPort}, authenticating with the
     * secret in {@code keyFile} ({@code null}: none).
     */
    public static PanelSetup of(Simulator sim, SimConfig config, int coachPort, Path keyFile) {
        String host = reachable(config.sockets().bind());
        return new PanelSetup(sim.engine(), config.sockets().bind(), new Endpoint(host, sim.visionPort()),
                new Endpoint(host, sim.actionPort()), coachPort, coachedSide(sim.engine()), config.outputs().record(),
                sim::actionTraffic, keyFile);
    }

    /** For an engine alone: the ports as configured, no traffic counters. */
    public static PanelSetup of(MatchEngine engine, SimConfig config, int coachPort) {
        String host = reachable(config.sockets().bind());
        return new PanelSetup(engine, config.sockets().bind(), new Endpoint(host, config.sockets().visionPort()),
                new Endpoint(host, config.sockets().actionPort()), coachPort, coachedSide(engine), config.outputs().record(), null,
                null);
    }

    /** The side the Coach button coaches: the east only when its robots alone are relayed from outside. */
    private static Side coachedSide(MatchEngine engine) {
        return engine.relayedRobots(Side.WEST) == 0 && engine.relayedRobots(Side.EAST) > 0 ? Side.EAST : Side.WEST;
    }

    /** A wildcard bind address is reached on loopback from this machine. */
    private static String reachable(String bind) {
        return isWildcard(bind) ? "127.0.0.1" : bind;
    }

    private static boolean isWildcard(String host) {
        return host.equals("0.0.0.0") || host.equals("::") || host.equals("[::]");
    }

    /**
     * Remote robots this coach waits for: five when its side's robots are relayed from outside, none for a built-in
     * team or a team the simulator hosts itself (a TeamBots team).
     */
    public int robotsNeeded() {
        return engine.relayedRobots(coachedSide);
    }

    /** How robot control systems address the coach: the bind address, or a placeholder for a wildcard bind. */
    public String coachHostForRobots() {
        return isWildcard(bind) ? "THIS-HOST" : bind;
    }

    /** What a robot control system adds to its command line for this simulator's secret ("" without one). */
    public String rcsSecretOption() {
        return keyFile == null ? "" : " --secret-file " + keyFile;
    }

    /**
     * The coach's configuration: the simulator's own endpoints, advertised with a LAN address when bound wide, and
     * its team secret (read from the key file: call off the Swing thread).
     */
    public CoachConfig coachConfig() {
        CoachConfig.Builder b = CoachConfig.builder().bindHost(bind).port(coachPort).vision(vision).sim(actions)
                .side(coachedSide).secret(keyFile == null ? null : TeamSecret.fromFile(keyFile).text());
        if (isWildcard(bind)) {
            try {
                b = b.advertiseHost(InetAddress.getLocalHost().getHostAddress());
            } catch (UnknownHostException e) {
                // robots on this machine still reach the loopback endpoints
            }
        }
        return b.build();
    }
}
