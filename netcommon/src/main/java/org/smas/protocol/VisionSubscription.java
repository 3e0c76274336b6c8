package org.smas.protocol;

/**
 * Subscriber → vision system over UDP: {@code CH c;TAG t;SUB port [robotId];} or {@code UNSUB port;}.
 * The address is the datagram's sender address; {@code port} is the UDP port frames go to.
 *
 * @param robotId the robot the subscriber controls, or 0 (coach, viewers)
 */
public record VisionSubscription(int channel, long tag, int port, int robotId, boolean subscribe)
        implements Message {
}
