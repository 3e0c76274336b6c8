package EDU.gatech.cc.is.clay;

import EDU.gatech.cc.is.abstractrobot.KinSensor;
import EDU.gatech.cc.is.util.Vec2;

/** The robot's opponent vectors (the robot's own cached array), passed through. */
public class va_Opponents_r extends NodeVec2Array {
    public static final boolean DEBUG = Node.DEBUG;
    private final KinSensor robot;

    public va_Opponents_r(KinSensor robot) {
        this.robot = robot;
    }

    @Override
    public Vec2[] Value(long timestamp) {
        return robot.getOpponents(timestamp);
    }
}
