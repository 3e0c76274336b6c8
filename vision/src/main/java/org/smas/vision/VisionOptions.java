package org.smas.vision;

import java.net.InetSocketAddress;
import java.net.NetworkInterface;
import java.time.Duration;
import java.util.function.LongSupplier;
import org.smas.auth.SessionSigner;
import org.smas.transport.MessageHandler;

/**
 * Settings of a {@link VisionSystem}. Start from {@link #defaults()}.
 *
 * @param bindHost          address to listen on for subscriptions ({@code null} = every interface)
 * @param port              UDP port for subscriptions (0 = ephemeral); frames are sent from it too
 * @param extraTarget       also send every frame here: a LAN broadcast address (e.g. 192.168.1.255:40005) or
 *                          a multicast group; {@code null} = subscribers only
 * @param networkInterface  the interface multicast frames leave by; {@code null} = the system's choice, which
 *                          on a machine with several interfaces is often the wrong one
 * @param subscriberTimeout forget a subscriber that has not renewed its subscription for this long
 *                          ({@link Duration#ZERO} = never); {@link VisionClient} renews every few seconds
 * @param maxSubscribers    refuse new subscribers beyond this many
 * @param stampSendTime     fill in a frame's send time (TK piece) when the caller left it at −1
 * @param microsClock       wall clock in µs since the epoch, for the send time stamp
 * @param otherMessages     receives any other message arriving on the port (e.g. robot actions when the
 *                          simulator shares the port), or {@code null} to count and ignore them
 * @param sessions          with a team secret, signs every frame for the simulator's session and makes only
 *                          authenticated subscriptions name a robot; {@code null} = frames unsigned, as always
 */
public record VisionOptions(String bindHost, int port, InetSocketAddress extraTarget, NetworkInterface networkInterface,
                            Duration subscriberTimeout, int maxSubscribers, boolean stampSendTime,
                            LongSupplier microsClock, MessageHandler otherMessages, SessionSigner sessions) {

    /** The port the reference set-up uses for vision (coach 40000 TCP, vision 40001 UDP, actions 40002 UDP). */
    public static final int DEFAULT_PORT = 40001;

    public VisionOptions {
        if (port < 0 || port > 65535) {
            throw new IllegalArgumentException("port out of range: " + port);
        }
        if (subscriberTimeout == null || subscriberTimeout.isNegative()) {
            throw new IllegalArgumentException("subscriber timeout must be >= 0");
        }
        if (maxSubscribers < 1) {
            throw new IllegalArgumentException("max subscribers must be >= 1");
        }
        if (microsClock == null) {
            throw new IllegalArgumentException("no clock");
        }
    }

    /** Every interface, port 40001, subscribers only, 30 s subscriber timeout, 64 subscribers, stamping on. */
    public static VisionOptions defaults() {
        return new VisionOptions(null, DEFAULT_PORT, null, null, Duration.ofSeconds(30), 64, true,
                VisionOptions::wallClockMicros, null, null);
    }

    public VisionOptions withBind(String host, int port) {
        return new VisionOptions(host, port, extraTarget, networkInterface, subscriberTimeout, maxSubscribers,
                stampSendTime, microsClock, otherMessages, sessions);
    }

    public VisionOptions withExtraTarget(InetSocketAddress target, NetworkInterface nic) {
        return new VisionOptions(bindHost, port, target, nic, subscriberTimeout, maxSubscribers, stampSendTime,
                microsClock, otherMessages, sessions);
    }

    public VisionOptions withSubscriberTimeout(Duration timeout) {
        return new VisionOptions(bindHost, port, extraTarget, networkInterface, timeout, maxSubscribers,
                stampSendTime, microsClock, otherMessages, sessions);
    }

    public VisionOptions withMaxSubscribers(int n) {
        return new VisionOptions(bindHost, port, extraTarget, networkInterface, subscriberTimeout, n, stampSendTime,
                microsClock, otherMessages, sessions);
    }

    public VisionOptions withSendTimeStamp(boolean on, LongSupplier clock) {
        return new VisionOptions(bindHost, port, extraTarget, networkInterface, subscriberTimeout, maxSubscribers, on,
                clock, otherMessages, sessions);
    }

    public VisionOptions withOtherMessages(MessageHandler handler) {
        return new VisionOptions(bindHost, port, extraTarget, networkInterface, subscriberTimeout, maxSubscribers,
                stampSendTime, microsClock, handler, sessions);
    }

    /** µs since the epoch from the system clock. */
    public static long wallClockMicros() {
        java.time.Instant now = java.time.Instant.now();
        return now.getEpochSecond() * 1_000_000L + now.getNano() / 1_000;
    }

    /** Signs every frame for the simulator's session and counts only authenticated subscriptions (team secret). */
    public VisionOptions withSessions(SessionSigner signer) {
        return new VisionOptions(bindHost, port, extraTarget, networkInterface, subscriberTimeout, maxSubscribers,
                stampSendTime, microsClock, otherMessages, signer);
    }
}
