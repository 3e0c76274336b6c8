package EDU.gatech.cc.is.clay;

import EDU.gatech.cc.is.abstractrobot.GoalSensor;
import EDU.gatech.cc.is.util.Vec2;

/** The robot's egocentric vector to its own goal, passed through (no cache). */
public class v_OurGoal_r extends NodeVec2 {
    public static final boolean DEBUG = Node.DEBUG;
    private final GoalSensor robot;

    public v_OurGoal_r(GoalSensor robot) {
        this.robot = robot;
    }

    @Override
    public Vec2 Value(long timestamp) {
        return robot.getOurGoal(timestamp);
    }
}
