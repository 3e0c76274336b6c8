package org.smas.sim.team;

import org.smas.protocol.VisionFrame;
import org.smas.rcs.behaviour.Command;
import org.smas.rcs.behaviour.PlayerBrain;
import org.smas.sim.match.Pilot;
import org.smas.sim.match.RobotCommand;

/** A built-in robot: the RCS behaviour code running in-process on the simulator's frame. */
final class BrainPilot implements Pilot {
    private final PlayerBrain brain;

    BrainPilot(PlayerBrain brain) {
        this.brain = brain;
    }

    @Override
    public RobotCommand decide(VisionFrame frame) {
        Command c = brain.decide(frame);
        return new RobotCommand(c.heading(), c.speed(), c.kick());
    }
}
