package EDU.gatech.cc.is.abstractrobot;

/** The control system of a SoccerBots robot: {@link #abstract_robot} is the robot as a {@link SocSmall}. */
public class ControlSystemSS extends ControlSystemS {
    protected SocSmall abstract_robot;

    public ControlSystemSS() {
    }

    @Override
    public final void init(Simple robot, long seed) {
        super.abstract_robot = robot;
        this.abstract_robot = (SocSmall) robot;
        this.seed = seed;
    }
}
