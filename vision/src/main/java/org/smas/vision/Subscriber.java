package org.smas.vision;

import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.time.Instant;

/**
 * One subscriber of the vision system: frames go to {@code address:port}.
 *
 * @param robotId  the robot the subscriber controls, or 0 (coach, viewer)
 * @param channel  the {@code CH} of its subscription (2 coach, 7 RCS)
 * @param since    when it first subscribed
 * @param lastSeen when it last renewed
 */
public record Subscriber(InetAddress address, int port, int robotId, int channel, Instant since, Instant lastSeen) {

    public InetSocketAddress target() {
        return new InetSocketAddress(address, port);
    }
}
