package EDU.gatech.cc.is.clay;

import EDU.gatech.cc.is.abstractrobot.BallSensor;
import EDU.gatech.cc.is.util.Vec2;

/** The robot's egocentric ball vector, passed through (no cache). */
public class v_Ball_r extends NodeVec2 {
    public static final boolean DEBUG = Node.DEBUG;
    private final BallSensor robot;

    public v_Ball_r(BallSensor robot) {
        this.robot = robot;
    }

    @Override
    public Vec2 Value(long timestamp) {
        return robot.getBall(timestamp);
    }
}
