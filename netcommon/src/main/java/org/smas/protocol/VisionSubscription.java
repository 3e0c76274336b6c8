package org.smas.protocol;

/**
 * Subscriber → vision system over UDP: {@code CH c;TAG t;SUB port [robotId];} or {@code UNSUB port;}.
 * The address is the datagram's sender address; {@code port} is the UDP port frames go to.
 *
 * @param robotId the robot the subscriber controls, or 0 (coach, viewers)
 * @param auth    with a team secret, {@code AU session counter mac} under the simulator session's key (the
 *                epoch field is the session's start; docs/SECURITY.md), or {@code null}
 */
public record VisionSubscription(int channel, long tag, int port, int robotId, boolean subscribe, ActionAuth auth)
        implements Message {

    /** An unauthenticated subscription (no {@code AU} piece). */
    public VisionSubscription(int channel, long tag, int port, int robotId, boolean subscribe) {
        this(channel, tag, port, robotId, subscribe, null);
    }

    /** This subscription with {@code a} as its {@code AU} piece ({@code null}: without). */
    public VisionSubscription withAuth(ActionAuth a) {
        return new VisionSubscription(channel, tag, port, robotId, subscribe, a);
    }
}
