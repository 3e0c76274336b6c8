package org.smas.protocol;

/**
 * RCS → simulator, long form: {@code CH 7;TAG t;ID id steer speed op;[DT decisionMicros;][PS receiverId;]}.
 * The TAG is the TAG of the vision frame answered.
 *
 * @param steer          desired heading, radians
 * @param speed          fraction of top speed, 0..1
 * @param op             {@link ActionOp#MOVE} or {@link ActionOp#MOVE_AND_KICK}
 * @param decisionMicros the RCS's own decision time for this frame (extension piece {@code DT}), or −1
 * @param passTo         when this action kicks on a pass instruction, the intended receiver (extension piece
 *                       {@code PS}), else 0; lets the simulator judge passes from ground truth
 */
public record RobotAction(long tag, int robotId, double steer, double speed, int op, long decisionMicros, int passTo)
        implements Message {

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
