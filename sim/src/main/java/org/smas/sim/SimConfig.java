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
 * which option and why. Grouped: the game, the sockets, the outputs and the waits; {@link #builder()} makes one.
 *
 * @param headless no control panel: the match starts by itself
 */
public record SimConfig(boolean headless, Game game, Sockets sockets, Outputs outputs, Waits waits) {

    /**
     * The match played.
     *
     * @param fclDir fuzzy rule directory of the built-in teams, or {@code null} for the bundled rules
     */
    public record Game(long seed, double minutes, int tickMs, ClockMode clock, TeamKind west, TeamKind east,
                       Path fclDir) {
    }

    /**
     * Where the simulator listens and sends.
     *
     * @param broadcast     also send every frame to this LAN broadcast address, or null
     * @param multicast     also send every frame to this multicast group, or null
     * @param interfaceName network interface for the broadcast or multicast, or null
     */
    public record Sockets(String bind, int visionPort, int actionPort, Endpoint broadcast, Endpoint multicast,
                          String interfaceName) {
    }

    /** The match log and the report, each null for none. */
    public record Outputs(Path record, Path summary) {
    }

    /**
     * @param startWhen remote robots that must subscribe before the match starts by itself, or −1 for all;
     *                  headless matches always start by themselves, with the control panel only when this is
     *                  given (≥ 0)
     */
    public record Waits(long failsafeMs, long lockstepTimeoutMs, int startWhen) {
    }

    public SimConfig {
        double minutes = game.minutes();
        int tickMs = game.tickMs();
        require(minutes > 0 && Double.isFinite(minutes), "--minutes must be a positive number, got " + minutes);
        require(tickMs >= 1 && tickMs <= 1000, "--tick-ms must be 1..1000, got " + tickMs);
        require(game.clock() != null, "--clock must be realtime or lockstep");
        require(game.west() != null && game.east() != null, "--west and --east must be remote, baseline or dmod");
        require(sockets.bind() != null && !sockets.bind().isBlank(), "--bind needs an address");
        requirePort("--vision-port", sockets.visionPort());
        requirePort("--action-port", sockets.actionPort());
        require(sockets.visionPort() == 0 || sockets.visionPort() != sockets.actionPort(),
                "--vision-port and --action-port must differ");
        require(sockets.broadcast() == null || sockets.multicast() == null, "give --broadcast or --multicast, not both");
        require(sockets.interfaceName() == null || sockets.multicast() != null || sockets.broadcast() != null,
                "--interface only applies with --multicast or --broadcast");
        require(waits.failsafeMs() > 0, "--failsafe-ms must be positive, got " + waits.failsafeMs());
        require(waits.lockstepTimeoutMs() > 0, "--lockstep-timeout-ms must be positive, got " + waits.lockstepTimeoutMs());
        require(game.fclDir() == null || Files.isDirectory(game.fclDir()),
                "--fcl-dir " + game.fclDir() + " is not a directory");
        require(waits.startWhen() >= -1, "--start-when must be 0 or more, got " + waits.startWhen());
        require(Math.round(minutes * 60_000 / tickMs) >= 1, "--minutes " + minutes + " is shorter than one tick");
    }

    /** A builder with {@code smas sim}'s defaults. */
    public static Builder builder() {
        return new Builder();
    }

    /** This configuration to change: a builder holding its values. */
    public Builder toBuilder() {
        return new Builder(headless, game, sockets, outputs, waits);
    }

    /**
     * Builds a {@link SimConfig}. Immutable: each setter returns a new builder with one value of its group replaced
     * and leaves this one as it was.
     */
    public static final class Builder {
        private final boolean headless;
        private final Game game;
        private final Sockets sockets;
        private final Outputs outputs;
        private final Waits waits;

        private Builder() {
            this(false, new Game(1, MatchSetup.DEFAULT_MINUTES, MatchSetup.DEFAULT_TICK_MS, ClockMode.REALTIME,
                    TeamKind.REMOTE, TeamKind.DMOD, null), new Sockets("127.0.0.1", 40001, 40002, null, null, null),
                    new Outputs(null, null), new Waits(EngineSettings.DEFAULT_FAILSAFE_MS,
                            EngineSettings.DEFAULT_LOCKSTEP_TIMEOUT_MS, -1));
        }

        private Builder(boolean headless, Game game, Sockets sockets, Outputs outputs, Waits waits) {
            this.headless = headless;
            this.game = game;
            this.sockets = sockets;
            this.outputs = outputs;
            this.waits = waits;
        }

        public Builder headless(boolean h) {
            return new Builder(h, game, sockets, outputs, waits);
        }

        public Builder game(Game g) {
            return new Builder(headless, g, sockets, outputs, waits);
        }

        public Builder teams(TeamKind west, TeamKind east) {
            return game(new Game(game.seed(), game.minutes(), game.tickMs(), game.clock(), west, east, game.fclDir()));
        }

        public Builder sockets(Sockets s) {
            return new Builder(headless, game, s, outputs, waits);
        }

        /** Loopback with ports the system picks. */
        public Builder anyLoopbackPorts() {
            return sockets(new Sockets("127.0.0.1", 0, 0, null, null, null));
        }

        public Builder outputs(Path record, Path summary) {
            return new Builder(headless, game, sockets, new Outputs(record, summary), waits);
        }

        public Builder waits(long failsafeMs, long lockstepTimeoutMs, int startWhen) {
            return new Builder(headless, game, sockets, outputs, new Waits(failsafeMs, lockstepTimeoutMs, startWhen));
        }

        public SimConfig build() {
            return new SimConfig(headless, game, sockets, outputs, waits);
        }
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
        return new MatchSetup(game.seed(), game.minutes(), game.tickMs(), game.west(), game.east(),
                game.clock() == ClockMode.LOCKSTEP);
    }

    public int remoteRobots() {
        return (game.west() == TeamKind.REMOTE ? 5 : 0) + (game.east() == TeamKind.REMOTE ? 5 : 0);
    }

    public EngineSettings engineSettings() {
        int when = waits.startWhen() < 0 ? remoteRobots() : waits.startWhen();
        boolean autoStart = headless || waits.startWhen() >= 0;
        return new EngineSettings(setup(), game.clock(), waits.failsafeMs(), waits.lockstepTimeoutMs(), autoStart, when,
                game.fclDir());
    }

    /** The broadcast or multicast target, resolved, or {@code null}. */
    public java.net.InetSocketAddress extraTarget() {
        Endpoint e = sockets.broadcast() != null ? sockets.broadcast() : sockets.multicast();
        if (e == null) {
            return null;
        }
        try {
            InetAddress a = InetAddress.getByName(e.host());
            if (sockets.multicast() != null && !a.isMulticastAddress()) {
                throw new IllegalArgumentException("--multicast " + e + " is not a multicast group");
            }
            return new java.net.InetSocketAddress(a, e.port());
        } catch (UnknownHostException ex) {
            throw new IllegalArgumentException("unknown host in " + e + ": " + ex.getMessage());
        }
    }

    /** The interface named by {@code --interface}, or {@code null}. */
    public NetworkInterface networkInterface() {
        String interfaceName = sockets.interfaceName();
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
