package org.smas.sim.testing;

import java.nio.file.Path;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.SeenObject;
import org.smas.protocol.VisionFrame;
import org.smas.sim.play.MatchSetup;
import org.smas.sim.play.Pilot;
import org.smas.sim.play.RelayedPilot;
import org.smas.sim.play.RobotCommand;
import org.smas.sim.play.Roster;
import org.smas.sim.play.TeamKind;

/**
 * A roster of simple deterministic pilots for tests that need matches without the RCS brains: every built-in
 * robot runs at the ball and kicks when it is close; remote robots are relayed.
 */
public final class ChaserRoster implements Roster {
    private final MatchSetup setup;
    private final RelayedPilot[] relayed = new RelayedPilot[ObjectIds.EAST_LAST + 1];

    public ChaserRoster(MatchSetup setup) {
        this.setup = setup;
    }

    public static Roster create(MatchSetup setup, Path fclDir) {
        return new ChaserRoster(setup);
    }

    @Override
    public Pilot apply(int robotId) {
        if (setup.team(ObjectIds.sideOf(robotId)) == TeamKind.REMOTE) {
            relayed[robotId] = new RelayedPilot(0);
            return relayed[robotId];
        }
        double speed = setup.team(ObjectIds.sideOf(robotId)) == TeamKind.DMOD ? 0.9 : 1.0;
        return frame -> chase(frame, robotId, speed);
    }

    private static RobotCommand chase(VisionFrame frame, int id, double speed) {
        SeenObject me = frame.object(id);
        SeenObject ball = frame.object(ObjectIds.BALL);
        double dx = ball.x() - me.x();
        double dy = ball.y() - me.y();
        // goalies hold their line
        if (ObjectIds.playerNumber(id) == 0) {
            double goalX = id <= ObjectIds.WEST_LAST ? -1.25 : 1.25;
            return new RobotCommand(Math.atan2(Math.max(-0.2, Math.min(0.2, ball.y())) - me.y(), goalX - me.x()),
                    0.5, true);
        }
        return new RobotCommand(Math.atan2(dy, dx), speed, dx * dx + dy * dy < 0.01);
    }

    @Override
    public RelayedPilot relayed(int robotId) {
        return relayed[robotId];
    }
}
