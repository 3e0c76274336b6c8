package org.smas.coach.permits;

import java.time.Instant;

/**
 * One row of the control panel's permit table.
 *
 * @param connected        false while the permit is only reserved for a reconnect
 * @param remoteAddress    host:port of the robot control system
 * @param name             the name the RCS gave, or {@code null}
 * @param role             the strategy code the robot is currently told ({@link org.smas.protocol.Strategy})
 * @param instructionsSent instructions queued to this robot so far
 * @param lastSeen         when the robot was last heard from (grant, request or heartbeat)
 */
public record PermitView(int robotId, boolean connected, String remoteAddress, String name, int role,
                         long instructionsSent, Instant lastSeen) {
}
