package EDU.gatech.cc.is.abstractrobot;

import EDU.gatech.cc.is.util.Vec2;

/** The two goals, as egocentric vectors to the middle of each goal mouth. */
public interface GoalSensor {
    Vec2 getOurGoal(long timestamp);

    Vec2 getOpponentsGoal(long timestamp);
}
