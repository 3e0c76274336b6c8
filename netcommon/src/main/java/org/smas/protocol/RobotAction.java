package org.smas.protocol;

/**
 * RCS → simulator, long form: {@code CH 7;TAG t;ID id steer speed op;[DT decisionMicros;][PS receiverId;][DS label;]}.
 * The TAG is the TAG of the vision frame answered.
 *
 * @param steer          desired heading, radians
 * @param speed          fraction of top speed, 0..1
 * @param op             {@link ActionOp#MOVE} or {@link ActionOp#MOVE_AND_KICK}
 * @param decisionMicros the RCS's own decision time for this frame (extension piece {@code DT}), or −1
 * @param passTo         when this action kicks on a pass instruction, the intended receiver (extension piece
 *                       {@code PS}), else 0; lets the simulator judge passes from ground truth
 * @param displayString  extension piece {@code DS}: the label the robot's team shows under it (TeamBots'
 *                       {@code setDisplayString}), {@code ""} for none, or {@code null} when the action does not say
 * @param auth           extension piece {@code AU}: the action's authentication under a team secret, or
 *                       {@code null}
 */
public record RobotAction(long tag, int robotId, double steer, double speed, int op, long decisionMicros, int passTo,
                          String displayString, ActionAuth auth) implements Message {

    /** An action without a label. */
    public RobotAction(long tag, int robotId, double steer, double speed, int op, long decisionMicros, int passTo,
                       ActionAuth auth) {
        this(tag, robotId, steer, speed, op, decisionMicros, passTo, null, auth);
    }

    /** An action without authentication (no team secret). */
    public RobotAction(long tag, int robotId, double steer, double speed, int op, long decisionMicros, int passTo) {
        this(tag, robotId, steer, speed, op, decisionMicros, passTo, null);
    }

    /** The same action carrying {@code a} ({@code null}: none). */
    public RobotAction withAuth(ActionAuth a) {
        return new RobotAction(tag, robotId, steer, speed, op, decisionMicros, passTo, displayString, a);
    }

    /** The same action carrying the label {@code label} ({@code ""}: none; {@code null}: the action does not say). */
    public RobotAction withDisplayString(String label) {
        return new RobotAction(tag, robotId, steer, speed, op, decisionMicros, passTo, label, auth);
    }

    /** An action that is not a pass kick. */
    public RobotAction(long tag, int robotId, double steer, double speed, int op, long decisionMicros) {
        this(tag, robotId, steer, speed, op, decisionMicros, 0);
    }

    @Override
    public int channel() {
        return Channel.RCS;
    }

    public boolean kick() {
        return op == ActionOp.MOVE_AND_KICK;
    }
}
