package EDU.gatech.cc.is.clay;

import EDU.gatech.cc.is.abstractrobot.KinSensor;
import EDU.gatech.cc.is.util.Vec2;

/** The robot's teammate vectors, passed through (no cache). */
public class va_Teammates_r extends NodeVec2Array {
    public static final boolean DEBUG = Node.DEBUG;
    private final KinSensor robot;

    public va_Teammates_r(KinSensor robot) {
        this.robot = robot;
    }

    @Override
    public Vec2[] Value(long timestamp) {
        return robot.getTeammates(timestamp);
    }
}
