package org.smas.sim.net;

import static org.assertj.core.api.Assertions.assertThat;

import java.net.InetSocketAddress;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.smas.protocol.ActionOp;
import org.smas.protocol.CodedAction;
import org.smas.protocol.Message;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.RobotAction;
import org.smas.protocol.Side;
import org.smas.protocol.VisionSubscription;

/** An action port of one team takes only its own robots' actions; everything else on it passes. */
class TeamGateTest {
    private static final InetSocketAddress RCS = new InetSocketAddress("127.0.0.1", 50011);

    private final List<Message> passed = new ArrayList<>();
    private final TeamGate east = new TeamGate(id -> ObjectIds.isRobot(id) && ObjectIds.sideOf(id) == Side.EAST,
            (m, from) -> passed.add(m));

    @Test
    void actionsForTheOtherTeamsRobotsAreRefusedAndCounted() {
        for (int id = ObjectIds.WEST_FIRST; id <= ObjectIds.WEST_LAST; id++) {
            east.onMessage(new RobotAction(1, id, 0, 1, ActionOp.MOVE_AND_KICK, -1), RCS);
        }
        east.onMessage(new CodedAction(1, ObjectIds.WEST_FIRST, 4), RCS);
        assertThat(passed).isEmpty();
        assertThat(east.otherTeam()).isEqualTo(ObjectIds.TEAM_SIZE + 1);
    }

    @Test
    void ownRobotsActionsAndOtherMessagesPass() {
        RobotAction own = new RobotAction(1, ObjectIds.EAST_FIRST, 0, 1, ActionOp.MOVE, -1);
        VisionSubscription sub = new VisionSubscription(org.smas.protocol.Channel.RCS, 1, 4000, 6, true);
        east.onMessage(own, RCS);
        east.onMessage(sub, RCS);
        assertThat(passed).containsExactly(own, sub);
        assertThat(east.otherTeam()).isZero();
    }
}
