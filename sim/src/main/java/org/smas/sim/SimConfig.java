package org.smas.sim;

import java.net.InetAddress;
import java.net.NetworkInterface;
import java.net.SocketException;
import java.net.UnknownHostException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.smas.protocol.Endpoint;
import org.smas.sim.play.MatchSetup;
import org.smas.sim.play.TeamKind;

/**
 * Everything {@code smas sim} was told, checked: a bad value fails here, at start, with a message saying
 * which option and why.
 *
 * @param startWhen remote robots that must subscribe before the match starts by itself, or −1 for all; headless
 *                  matches always start by themselves, with the control panel only when this is given (≥ 0)
 */
public record SimConfig(boolean headless, long seed, double minutes, int tickMs, ClockMode clock, TeamKind west,
                        TeamKind east, String bind, int visionPort, int actionPort, Endpoint broadcast,
                        Endpoint multicast, String interfaceName, Path record, Path summary, long failsafeMs,
                        long lockstepTimeoutMs, Path fclDir, int startWhen) {

    public SimConfig {
        require(minutes > 0 && Double.isFinite(minutes), "--minutes must be a positive number, got " + minutes);
        require(tickMs >= 1 && tickMs <= 1000, "--tick-ms must be 1..1000, got " + tickMs);
        require(clock != null, "--clock must be realtime or lockstep");
        require(west != null && east != null, "--west and --east must be remote, baseline or dmod");
        require(bind != null && !bind.isBlank(), "--bind needs an address");
        requirePort("--vision-port", visionPort);
        requirePort("--action-port", actionPort);
        require(visionPort == 0 || visionPort != actionPort, "--vision-port and --action-port must differ");
        require(broadcast == null || multicast == null, "give --broadcast or --multicast, not both");
        require(interfaceName == null || multicast != null || broadcast != null,
                "--interface only applies with --multicast or --broadcast");
        require(failsafeMs > 0, "--failsafe-ms must be positive, got " + failsafeMs);
        require(lockstepTimeoutMs > 0, "--lockstep-timeout-ms must be positive, got " + lockstepTimeoutMs);
        require(fclDir == null || Files.isDirectory(fclDir), "--fcl-dir " + fclDir + " is not a directory");
        require(startWhen >= -1, "--start-when must be 0 or more, got " + startWhen);
        require(Math.round(minutes * 60_000 / tickMs) >= 1, "--minutes " + minutes + " is shorter than one tick");
    }

    private static void require(boolean ok, String message) {
        if (!ok) {
            throw new IllegalArgumentException(message);
        }
    }

    private static void requirePort(String option, int port) {
        require(port >= 0 && port <= 65535, option + " must be 0..65535, got " + port);
    }

    public MatchSetup setup() {
        return new MatchSetup(seed, minutes, tickMs, west, east, clock == ClockMode.LOCKSTEP);
    }

    public int remoteRobots() {
        return (west == TeamKind.REMOTE ? 5 : 0) + (east == TeamKind.REMOTE ? 5 : 0);
    }

    public EngineSettings engineSettings() {
        int when = startWhen < 0 ? remoteRobots() : startWhen;
        boolean autoStart = headless || startWhen >= 0;
        return new EngineSettings(setup(), clock, failsafeMs, lockstepTimeoutMs, autoStart, when, fclDir);
    }

    /** The broadcast or multicast target, resolved, or {@code null}. */
    public java.net.InetSocketAddress extraTarget() {
        Endpoint e = broadcast != null ? broadcast : multicast;
        if (e == null) {
            return null;
        }
        try {
            InetAddress a = InetAddress.getByName(e.host());
            if (multicast != null && !a.isMulticastAddress()) {
                throw new IllegalArgumentException("--multicast " + e + " is not a multicast group");
            }
            return new java.net.InetSocketAddress(a, e.port());
        } catch (UnknownHostException ex) {
            throw new IllegalArgumentException("unknown host in " + e + ": " + ex.getMessage());
        }
    }

    /** The interface named by {@code --interface}, or {@code null}. */
    public NetworkInterface networkInterface() {
        if (interfaceName == null) {
            return null;
        }
        try {
            NetworkInterface nic = NetworkInterface.getByName(interfaceName);
            if (nic == null) {
                throw new IllegalArgumentException("--interface " + interfaceName + ": no such network interface");
            }
            return nic;
        } catch (SocketException e) {
            throw new IllegalArgumentException("--interface " + interfaceName + ": " + e.getMessage());
        }
    }
}
