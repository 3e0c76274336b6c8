package org.smas.transport;

import java.time.Duration;
import org.smas.protocol.Channel;
import org.smas.transport.fault.FaultSpec;

/**
 * Settings of a TCP connection (server side: every accepted connection). Start from {@link #defaults()}.
 *
 * @param maxLineLength     longest line (message) accepted; longer lines are counted, dropped and skipped
 * @param idleTimeout       close a connection when nothing arrived for this long; {@link Duration#ZERO} = never
 * @param heartbeatInterval send a heartbeat when nothing was written for this long; ZERO = never
 * @param heartbeatChannel  the {@code CH} code written in heartbeats (7 for an RCS, 2 for the coach)
 * @param writeLowWater     outbound queue low water mark in bytes
 * @param writeHighWater    outbound queue high water mark in bytes: above it sends are refused and counted
 * @param connectTimeout    client connect timeout
 * @param dropLogInterval   at most one drop warning per peer per this interval
 * @param ioThreads         event loop threads
 * @param faults            faults injected into every message written ({@link FaultSpec#NONE} = none)
 * @param faultsSeed        seed of the injected faults (mixed with each connection's peer address)
 */
public record TcpOptions(int maxLineLength, Duration idleTimeout, Duration heartbeatInterval, int heartbeatChannel,
                         int writeLowWater, int writeHighWater, Duration connectTimeout, Duration dropLogInterval,
                         int ioThreads, FaultSpec faults, long faultsSeed) {

    public TcpOptions {
        if (maxLineLength < 16) {
            throw new IllegalArgumentException("max line length too small: " + maxLineLength);
        }
        if (idleTimeout.isNegative() || heartbeatInterval.isNegative()) {
            throw new IllegalArgumentException("negative idle timeout or heartbeat interval");
        }
        if (!Channel.isKnown(heartbeatChannel)) {
            throw new IllegalArgumentException("unknown heartbeat channel " + heartbeatChannel);
        }
        if (writeLowWater <= 0 || writeHighWater < writeLowWater) {
            throw new IllegalArgumentException("water marks must satisfy 0 < low <= high");
        }
        if (ioThreads < 1) {
            throw new IllegalArgumentException("io threads must be >= 1");
        }
        if (faults == null) {
            faults = FaultSpec.NONE;
        }
    }

    /** 4096-character lines, no idle timeout, no heartbeats, 64 KiB outbound queue, 5 s connect timeout. */
    public static TcpOptions defaults() {
        return new TcpOptions(4096, Duration.ZERO, Duration.ZERO, Channel.RCS, 32 * 1024, 64 * 1024,
                Duration.ofSeconds(5), Duration.ofSeconds(10), 1, FaultSpec.NONE, 1);
    }

    public TcpOptions withMaxLineLength(int n) {
        return new TcpOptions(n, idleTimeout, heartbeatInterval, heartbeatChannel, writeLowWater, writeHighWater,
                connectTimeout, dropLogInterval, ioThreads, faults, faultsSeed);
    }

    public TcpOptions withIdleTimeout(Duration d) {
        return new TcpOptions(maxLineLength, d, heartbeatInterval, heartbeatChannel, writeLowWater, writeHighWater,
                connectTimeout, dropLogInterval, ioThreads, faults, faultsSeed);
    }

    /** Heartbeats every {@code interval} of write silence, with {@code channel} as their {@code CH}. */
    public TcpOptions withHeartbeat(Duration interval, int channel) {
        return new TcpOptions(maxLineLength, idleTimeout, interval, channel, writeLowWater, writeHighWater,
                connectTimeout, dropLogInterval, ioThreads, faults, faultsSeed);
    }

    public TcpOptions withWaterMarks(int low, int high) {
        return new TcpOptions(maxLineLength, idleTimeout, heartbeatInterval, heartbeatChannel, low, high,
                connectTimeout, dropLogInterval, ioThreads, faults, faultsSeed);
    }

    public TcpOptions withConnectTimeout(Duration d) {
        return new TcpOptions(maxLineLength, idleTimeout, heartbeatInterval, heartbeatChannel, writeLowWater,
                writeHighWater, d, dropLogInterval, ioThreads, faults, faultsSeed);
    }

    public TcpOptions withDropLogInterval(Duration d) {
        return new TcpOptions(maxLineLength, idleTimeout, heartbeatInterval, heartbeatChannel, writeLowWater,
                writeHighWater, connectTimeout, d, ioThreads, faults, faultsSeed);
    }

    public TcpOptions withIoThreads(int n) {
        return new TcpOptions(maxLineLength, idleTimeout, heartbeatInterval, heartbeatChannel, writeLowWater,
                writeHighWater, connectTimeout, dropLogInterval, n, faults, faultsSeed);
    }

    /** Injects {@code spec}'s faults into every message written on these connections (tests, {@code --faults}). */
    public TcpOptions withFaults(FaultSpec spec, long seed) {
        return new TcpOptions(maxLineLength, idleTimeout, heartbeatInterval, heartbeatChannel, writeLowWater,
                writeHighWater, connectTimeout, dropLogInterval, ioThreads, spec, seed);
    }
}
