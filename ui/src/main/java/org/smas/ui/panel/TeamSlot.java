package org.smas.ui.panel;

import org.smas.coach.permits.PermitView;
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
 * @param drops          its actions the simulator dropped, by cause
 * @param failsafe       stopped because its actions stopped
 * @param subscribed     its controller subscribed to vision frames
 */
record TeamSlot(int robotId, Link link, String address, String role, long answered, double lastResponseMs,
                DropCounts drops, boolean failsafe, boolean subscribed) {

    enum Link {
        CONNECTED("connected"), RESERVED("reconnecting"), VISION_ONLY("on vision (other coach)"), FREE("—");

        final String text;

        Link(String text) {
            this.text = text;
        }
    }

    static TeamSlot of(int robotId, PermitView permit, RobotView robot, ActionIntake intake) {
        boolean subscribed = robot != null && robot.subscribed();
        Link link = permit != null ? (permit.connected() ? Link.CONNECTED : Link.RESERVED)
                : subscribed ? Link.VISION_ONLY : Link.FREE;
        String address = permit == null || permit.remoteAddress() == null ? "" : permit.remoteAddress();
        String role = permit == null ? "" : Strategy.name(permit.role());
        long answered = intake.acceptedFrom(robotId);
        long micros = intake.lastResponseMicros(robotId);
        return new TeamSlot(robotId, link, address, role, answered, answered == 0 ? -1 : micros / 1000.0,
                DropCounts.ofRobot(intake, robotId), robot != null && robot.failsafe(), subscribed);
    }

    boolean connected() {
        return link == Link.CONNECTED;
    }
}
