package org.smas.vision;

import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.net.NetworkInterface;
import java.time.Duration;
import org.smas.auth.TeamSecret;
import org.smas.protocol.Channel;
import org.smas.protocol.ObjectIds;
import org.smas.transport.MessageHandler;

/**
 * Settings of a {@link VisionClient}.
 *
 * @param vision           where the vision system listens for subscriptions
 * @param bindHost         local address to receive frames on ({@code null} = every interface)
 * @param bindPort         local UDP port (0 = ephemeral); this is the port the subscription names
 * @param channel          {@code CH} of the subscription: 7 for an RCS, 2 for the coach
 * @param robotId          the robot the subscriber controls, or 0
 * @param retry            re-send interval until the first frame arrives
 * @param keepAlive        re-send interval once frames flow (must be well under the vision system's time-out)
 * @param otherMessages    receives other messages arriving on the port (e.g. game state changes), or {@code null}
 * @param multicastGroup   instead of subscribing, join this group (the vision system's extra target; bind
 *                         its port), or {@code null}
 * @param networkInterface the interface to join the group on ({@code null} = the system's choice, often the
 *                         wrong one on a machine with several interfaces)
 * @param secret           the team secret: only frames signed for the simulator's session are taken, and the
 *                         subscriptions are signed; {@code null} = frames taken unsigned, as always
 */
public record VisionClientOptions(InetSocketAddress vision, String bindHost, int bindPort, int channel, int robotId,
                                  Duration retry, Duration keepAlive, MessageHandler otherMessages,
                                  InetAddress multicastGroup, NetworkInterface networkInterface, TeamSecret secret) {

    public VisionClientOptions {
        if (vision == null && multicastGroup == null) {
            throw new IllegalArgumentException("no vision endpoint");
        }
        if (!Channel.isKnown(channel)) {
            throw new IllegalArgumentException("unknown channel " + channel);
        }
        if (robotId != 0 && !ObjectIds.isRobot(robotId)) {
            throw new IllegalArgumentException("robot id must be 0 or 6..15: " + robotId);
        }
        if (retry.isZero() || retry.isNegative() || keepAlive.compareTo(retry) < 0) {
            throw new IllegalArgumentException("need 0 < retry <= keepAlive");
        }
        if (multicastGroup != null && !multicastGroup.isMulticastAddress()) {
            throw new IllegalArgumentException("not a multicast address: " + multicastGroup);
        }
    }

    /** Subscribes for {@code channel}/{@code robotId}, retrying every second, renewing every 3 s. */
    public static VisionClientOptions of(InetSocketAddress vision, int channel, int robotId) {
        return new VisionClientOptions(vision, null, 0, channel, robotId, Duration.ofSeconds(1), Duration.ofSeconds(3),
                null, null, null, null);
    }

    /**
     * Receives the frames the vision system multicasts to {@code group:port} (its extra target) on interface
     * {@code nic}, without subscribing.
     */
    public static VisionClientOptions multicast(InetAddress group, int port, NetworkInterface nic, int channel,
                                                int robotId) {
        return new VisionClientOptions(null, null, port, channel, robotId, Duration.ofSeconds(1), Duration.ofSeconds(3),
                null, group, nic, null);
    }

    public VisionClientOptions withBind(String host, int port) {
        return new VisionClientOptions(vision, host, port, channel, robotId, retry, keepAlive, otherMessages,
                multicastGroup, networkInterface, secret);
    }

    public VisionClientOptions withIntervals(Duration retry, Duration keepAlive) {
        return new VisionClientOptions(vision, bindHost, bindPort, channel, robotId, retry, keepAlive, otherMessages,
                multicastGroup, networkInterface, secret);
    }

    public VisionClientOptions withOtherMessages(MessageHandler handler) {
        return new VisionClientOptions(vision, bindHost, bindPort, channel, robotId, retry, keepAlive, handler,
                multicastGroup, networkInterface, secret);
    }

    /** Receive the frames the vision system multicasts to {@code group} on {@code port}, without subscribing. */
    public VisionClientOptions withMulticast(InetAddress group, int port, NetworkInterface nic) {
        return new VisionClientOptions(vision, bindHost, port, channel, robotId, retry, keepAlive, otherMessages,
                group, nic, secret);
    }

    /** Takes only frames signed for the simulator's session and signs the subscriptions (team secret). */
    public VisionClientOptions withSecret(TeamSecret teamSecret) {
        return new VisionClientOptions(vision, bindHost, bindPort, channel, robotId, retry, keepAlive, otherMessages,
                multicastGroup, networkInterface, teamSecret);
    }
}
