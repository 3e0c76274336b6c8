package org.smas.sim;

import org.smas.protocol.Side;

/**
 * One robot in a {@link WorldSnapshot}.
 *
 * @param id             robot id (6–15)
 * @param side           its team's side
 * @param x              position
 * @param y              position
 * @param heading        heading in [0, 2π)
 * @param remote         commanded over the network
 * @param subscribed     (remote robots) subscribed to vision
 * @param actionsApplied (remote robots) actions taken into effect
 * @param actionsDropped (remote robots) actions dropped
 * @param failsafe       (remote robots) stopped because its actions stopped
 */
public record RobotView(int id, Side side, double x, double y, double heading, boolean remote, boolean subscribed,
                        long actionsApplied, long actionsDropped, boolean failsafe) {
}
