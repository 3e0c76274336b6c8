package EDU.gatech.cc.is.clay;

import EDU.gatech.cc.is.abstractrobot.KickActuator;

/** Whether the robot can kick now, asked live. */
public class b_CanKick_r extends NodeBoolean {
    public static final boolean DEBUG = Node.DEBUG;
    private final KickActuator robot;

    public b_CanKick_r(KickActuator robot) {
        this.robot = robot;
    }

    @Override
    public boolean Value(long timestamp) {
        return robot.canKick(timestamp);
    }
}
