package org.smas.transport;

import java.net.InetAddress;
import java.net.NetworkInterface;
import java.time.Duration;
import org.smas.transport.fault.FaultSpec;

/**
 * Settings of a {@link UdpTransport}. Start from {@link #defaults()} and change what you need.
 *
 * @param maxDatagramSize  longest datagram accepted (longer ones are counted as oversized and dropped)
 * @param receiveBuffer    socket receive buffer in bytes (SO_RCVBUF), absorbs bursts
 * @param broadcast        allow sending to a broadcast address (SO_BROADCAST)
 * @param multicastGroup   a multicast group to join, or {@code null}
 * @param networkInterface the interface for multicast (join and send), or {@code null} for the system's
 *                         choice — which is often the wrong one on a machine with several interfaces
 * @param writeLowWater    outbound queue low water mark in bytes (sending resumes below it)
 * @param writeHighWater   outbound queue high water mark in bytes (sends are dropped above it)
 * @param dropLogInterval  at most one drop warning per sender per this interval
 * @param ioThreads        event loop threads
 * @param faults           faults injected into every datagram sent ({@link FaultSpec#NONE} = none)
 * @param faultsSeed       seed of the injected faults
 */
public record UdpOptions(int maxDatagramSize, int receiveBuffer, boolean broadcast, InetAddress multicastGroup,
                         NetworkInterface networkInterface, int writeLowWater, int writeHighWater,
                         Duration dropLogInterval, int ioThreads, FaultSpec faults, long faultsSeed) {

    public UdpOptions {
        if (maxDatagramSize < 64 || maxDatagramSize > 65507) {
            throw new IllegalArgumentException("max datagram size must be 64..65507: " + maxDatagramSize);
        }
        if (writeLowWater <= 0 || writeHighWater < writeLowWater) {
            throw new IllegalArgumentException("water marks must satisfy 0 < low <= high");
        }
        if (receiveBuffer < 1024) {
            throw new IllegalArgumentException("receive buffer too small: " + receiveBuffer);
        }
        if (ioThreads < 1) {
            throw new IllegalArgumentException("io threads must be >= 1");
        }
        if (multicastGroup != null && !multicastGroup.isMulticastAddress()) {
            throw new IllegalArgumentException("not a multicast address: " + multicastGroup);
        }
        if (faults == null) {
            faults = FaultSpec.NONE;
        }
    }

    public static UdpOptions defaults() {
        return new UdpOptions(4096, 1 << 20, false, null, null, 256 * 1024, 1024 * 1024, Duration.ofSeconds(10), 1,
                FaultSpec.NONE, 1);
    }

    public UdpOptions withMaxDatagramSize(int bytes) {
        return new UdpOptions(bytes, receiveBuffer, broadcast, multicastGroup, networkInterface, writeLowWater,
                writeHighWater, dropLogInterval, ioThreads, faults, faultsSeed);
    }

    public UdpOptions withBroadcast(boolean on) {
        return new UdpOptions(maxDatagramSize, receiveBuffer, on, multicastGroup, networkInterface, writeLowWater,
                writeHighWater, dropLogInterval, ioThreads, faults, faultsSeed);
    }

    public UdpOptions withMulticast(InetAddress group, NetworkInterface nic) {
        return new UdpOptions(maxDatagramSize, receiveBuffer, broadcast, group, nic, writeLowWater, writeHighWater,
                dropLogInterval, ioThreads, faults, faultsSeed);
    }

    public UdpOptions withNetworkInterface(NetworkInterface nic) {
        return new UdpOptions(maxDatagramSize, receiveBuffer, broadcast, multicastGroup, nic, writeLowWater,
                writeHighWater, dropLogInterval, ioThreads, faults, faultsSeed);
    }

    public UdpOptions withWaterMarks(int low, int high) {
        return new UdpOptions(maxDatagramSize, receiveBuffer, broadcast, multicastGroup, networkInterface, low, high,
                dropLogInterval, ioThreads, faults, faultsSeed);
    }

    public UdpOptions withDropLogInterval(Duration interval) {
        return new UdpOptions(maxDatagramSize, receiveBuffer, broadcast, multicastGroup, networkInterface,
                writeLowWater, writeHighWater, interval, ioThreads, faults, faultsSeed);
    }

    public UdpOptions withReceiveBuffer(int bytes) {
        return new UdpOptions(maxDatagramSize, bytes, broadcast, multicastGroup, networkInterface, writeLowWater,
                writeHighWater, dropLogInterval, ioThreads, faults, faultsSeed);
    }

    public UdpOptions withIoThreads(int n) {
        return new UdpOptions(maxDatagramSize, receiveBuffer, broadcast, multicastGroup, networkInterface,
                writeLowWater, writeHighWater, dropLogInterval, n, faults, faultsSeed);
    }

    /** Injects {@code spec}'s faults into every datagram this socket sends (tests, {@code --faults}). */
    public UdpOptions withFaults(FaultSpec spec, long seed) {
        return new UdpOptions(maxDatagramSize, receiveBuffer, broadcast, multicastGroup, networkInterface,
                writeLowWater, writeHighWater, dropLogInterval, ioThreads, spec, seed);
    }
}
