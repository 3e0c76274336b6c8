package org.smas.sim.team;

import org.slf4j.Logger;
import org.slf4j.LoggerFactory;
import org.smas.protocol.VisionFrame;
import org.smas.rcs.behaviour.Command;
import org.smas.rcs.behaviour.PlayerBrain;
import org.smas.sim.play.Pilot;
import org.smas.sim.play.RobotCommand;

/**
 * A built-in robot: the RCS behaviour code running in-process on the simulator's frame. A brain that fails on
 * a frame keeps its previous command for that tick (reported once) instead of stopping the match.
 */
final class BrainPilot implements Pilot {
    private static final Logger LOG = LoggerFactory.getLogger(BrainPilot.class);

    private final PlayerBrain brain;
    private long failures;

    BrainPilot(PlayerBrain brain) {
        this.brain = brain;
    }

    @Override
    public RobotCommand decide(VisionFrame frame) {
        Command c;
        try {
            c = brain.decide(frame);
        } catch (RuntimeException e) {
            if (failures++ == 0) {
                LOG.error("robot {}: behaviour failed at tick {}; keeping its last command", brain.robotId(),
                        frame.tick(), e);
            }
            return null;
        }
        return c == null ? null : new RobotCommand(c.heading(), c.speed(), c.kick());
    }
}
