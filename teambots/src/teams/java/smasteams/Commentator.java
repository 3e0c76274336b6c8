package smasteams;

import EDU.gatech.cc.is.abstractrobot.ControlSystemSS;
import EDU.gatech.cc.is.util.Vec2;

/**
 * A chaser that talks: every robot drives at the ball and kicks it whenever it can, and says on its console
 * (System.out and System.err, as TeamBots teams print) when the trial starts and ends. A fixture for where a
 * team's console output goes; it plays no style worth measuring.
 */
public class Commentator extends ControlSystemSS {
    private int me;

    @Override
    public void trialInit() {
        me = abstract_robot.getPlayerNumber(-1);
        System.out.println("robot " + me + ": kick-off");
    }

    @Override
    public int takeStep() {
        long t = abstract_robot.getTime();
        Vec2 ball = abstract_robot.getBall(t);
        abstract_robot.setSteerHeading(t, ball.t);
        abstract_robot.setSpeed(t, 1.0);
        abstract_robot.setDisplayString("chases \u2192 ball"); // not ASCII: the simulator shows "chases ? ball"
        if (abstract_robot.canKick(t)) {
            abstract_robot.kick(t);
        }
        return CSSTAT_OK;
    }

    @Override
    public void trialEnd() {
        System.err.println("robot " + me + ": final whistle at " + abstract_robot.getTime() + " ms");
    }
}
