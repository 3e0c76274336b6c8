package org.smas.coach.permits;

/**
 * One control permit: robot {@code robotId} is driven by the robot control system on the other end of
 * {@code connection}. While the connection is down the permit is kept as a reservation until
 * {@code reservedUntilMillis}, so that the same RCS can reconnect and get its id back.
 *
 * @param connection          the transport's connection object (identity), or {@code null} while reserved
 * @param host                the RCS's host address (a reconnect must come from the same host)
 * @param remoteAddress       host:port of the current or last connection, for display
 * @param name                the name the RCS gave, or {@code null}
 * @param grantedMillis       when the permit was (last) granted
 * @param reservedUntilMillis while disconnected: when the reservation lapses; −1 while connected
 */
public record ControlPermit(int robotId, Object connection, String host, String remoteAddress, String name,
                            long grantedMillis, long reservedUntilMillis) {

    public boolean connected() {
        return connection != null;
    }

    ControlPermit disconnected(long untilMillis) {
        return new ControlPermit(robotId, null, host, remoteAddress, name, grantedMillis, untilMillis);
    }
}
