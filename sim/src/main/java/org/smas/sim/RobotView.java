package org.smas.sim;

import org.smas.protocol.Side;
import org.smas.sim.play.DisplayString;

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
 * @param displayString  the label its team shows under it (TeamBots' {@code setDisplayString}), "" for none
 */
public record RobotView(int id, Side side, double x, double y, double heading, boolean remote, boolean subscribed,
                        long actionsApplied, long actionsDropped, boolean failsafe, String displayString) {

    public RobotView {
        displayString = displayString == null ? DisplayString.NONE : displayString;
    }

    /** A robot without a label. */
    public RobotView(int id, Side side, double x, double y, double heading, boolean remote, boolean subscribed,
                     long actionsApplied, long actionsDropped, boolean failsafe) {
        this(id, side, x, y, heading, remote, subscribed, actionsApplied, actionsDropped, failsafe, DisplayString.NONE);
    }
}
