package org.smas.sim.net;

import java.net.InetSocketAddress;
import java.util.concurrent.atomic.LongAdder;
import java.util.function.IntPredicate;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;
import org.smas.protocol.CodedAction;
import org.smas.protocol.Message;
import org.smas.protocol.RobotAction;
import org.smas.transport.DropLog;
import org.smas.transport.MessageHandler;

/**
 * The first gate of a team's action port when two coached teams meet, each on its own ports: an action for a robot
 * of the other team is refused before any key is checked, so one team's RCS (which holds its own team's secret)
 * cannot act for the other side's robots, whatever it signs. Refusals are counted ({@code other_team}) and logged at
 * most once per sender every 10 s. Everything else goes on. Runs on the action socket's thread.
 */
public final class TeamGate implements MessageHandler {
    private static final Logger LOG = LoggerFactory.getLogger(TeamGate.class);
    private static final long LOG_INTERVAL_NANOS = 10_000_000_000L;

    private final IntPredicate ours;
    private final MessageHandler next;
    private final LongAdder otherTeam = new LongAdder();
    private final DropLog dropLog = new DropLog(LOG, LOG_INTERVAL_NANOS);

    /** @param ours the robot ids whose actions this port takes */
    public TeamGate(IntPredicate ours, MessageHandler next) {
        this.ours = ours;
        this.next = next;
    }

    @Override
    public void onMessage(Message m, InetSocketAddress sender) {
        int robot = m instanceof RobotAction a ? a.robotId() : m instanceof CodedAction c ? c.robotId() : -1;
        if (robot < 0 || ours.test(robot)) {
            next.onMessage(m, sender);
            return;
        }
        otherTeam.increment();
        dropLog.warn(sender, "refused action", () -> "robot " + robot + " belongs to the other team, whose actions "
                + "come to its own port");
    }

    /** Actions refused because they were for the other team's robots. */
    public long otherTeam() {
        return otherTeam.sum();
    }
}
