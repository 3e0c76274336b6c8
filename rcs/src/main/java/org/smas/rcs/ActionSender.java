package org.smas.rcs;

import java.util.function.IntConsumer;
import org.smas.protocol.ActionOp;
import org.smas.protocol.RobotAction;
import org.smas.protocol.VisionFrame;
import org.smas.rcs.behaviour.Command;

/**
 * Where a robot's decisions go, whoever plays it: each command as an action to the sink, counted in the stats, and
 * the end of the game told once (a robot may decide on several frames of an ended game).
 */
final class ActionSender {
    private final RobotDecider.ActionSink sink;
    private final DecisionStats stats;
    private final IntConsumer onEnded;
    private boolean ended;

    ActionSender(RobotDecider.ActionSink sink, DecisionStats stats, IntConsumer onEnded) {
        this.sink = sink;
        this.stats = stats;
        this.onEnded = onEnded;
    }

    /**
     * Sends {@code robotId}'s command on {@code frame}, decided in {@code micros}.
     *
     * @param passTo        the receiver of a pass kick, or 0
     * @param displayString the robot's label, or {@code null} for none
     */
    void send(VisionFrame frame, int robotId, Command c, long micros, int passTo, String displayString) {
        stats.recordDecision(micros);
        sink.send(new RobotAction(frame.tag(), robotId, c.heading(), c.speed(),
                c.kick() ? ActionOp.MOVE_AND_KICK : ActionOp.MOVE, micros, passTo, displayString, null));
        stats.actionSent();
    }

    /** The robot's action for a frame of the ended game was sent: tells it, the first time only. */
    void gameEnded(int robotId) {
        if (!ended) {
            ended = true;
            onEnded.accept(robotId);
        }
    }
}
