package org.smas.sim.panel;

import org.smas.coach.PermitView;
import org.smas.protocol.Strategy;
import org.smas.sim.RobotView;
import org.smas.sim.net.ActionIntake;

/**
 * One of the five team slots as the side panel lists it: who holds the robot's permit, what it is told, and how
 * it answers frames.
 *
 * @param robotId        the robot
 * @param link           {@link Link#CONNECTED}, {@link Link#RESERVED} (dropped, its id kept for a reconnect) or
 *                       {@link Link#FREE}
 * @param address        host:port of the robot control system, or "" when free
 * @param role           the strategy the coach tells it, or "" when free
 * @param answered       frames it answered (actions accepted by the simulator)
 * @param lastResponseMs response time of its latest action, or −1 before any
 * @param dropped        its actions the simulator dropped
 * @param failsafe       stopped because its actions stopped
 */
record TeamSlot(int robotId, Link link, String address, String role, long answered, double lastResponseMs,
                long dropped, boolean failsafe) {

    enum Link {
        CONNECTED("connected"), RESERVED("reconnecting"), FREE("—");

        final String text;

        Link(String text) {
            this.text = text;
        }
    }

    static TeamSlot of(int robotId, PermitView permit, RobotView robot, ActionIntake intake) {
        Link link = permit == null ? Link.FREE : permit.connected() ? Link.CONNECTED : Link.RESERVED;
        String address = permit == null || permit.remoteAddress() == null ? "" : permit.remoteAddress();
        if (permit != null && permit.name() != null && !permit.name().isBlank()) {
            address = permit.name() + " @ " + address;
        }
        String role = permit == null ? "" : Strategy.name(permit.role());
        long answered = intake.acceptedFrom(robotId);
        long micros = intake.lastResponseMicros(robotId);
        return new TeamSlot(robotId, link, address, role, answered, answered == 0 ? -1 : micros / 1000.0,
                robot == null ? 0 : robot.actionsDropped(), robot != null && robot.failsafe());
    }

    boolean connected() {
        return link == Link.CONNECTED;
    }
}
