package EDU.gatech.cc.is.abstractrobot;

import EDU.cmu.cs.coral.util.TBDictionary;
import EDU.gatech.cc.is.util.Vec2;
import java.awt.Color;

/**
 * Time, position, heading, speed, display string, base speed and id of a robot. Old team binaries name this
 * interface in their method references, so every method stays declared here, where TeamBots declares it.
 * Timestamps are the team's {@code getTime()}; these methods ignore them.
 */
public interface SimpleInterface {
    /** Simulated milliseconds since the start. */
    long getTime();

    /** Global position of the robot's centre (a copy). */
    Vec2 getPosition(long timestamp);

    /** The heading the robot actually has now (radians). */
    double getSteerHeading(long timestamp);

    /** Requests a heading (normalised into [0, 2π)); it persists until changed. */
    void setSteerHeading(long timestamp, double heading);

    /** Requests a speed fraction of the base speed, clipped to [0, 1]; it persists. */
    void setSpeed(long timestamp, double speed);

    /** Sets the base speed in m/s, clipped to [0, MAX_TRANSLATION]. */
    void setBaseSpeed(double speed);

    /** A text label shown by the robot; no effect on play. */
    void setDisplayString(String s);

    /** The simulator's object id (not the player number). */
    int getID();

    int getID(long timestamp);

    void setID(int id);

    /** Egocentric vectors to the obstacles within range (here: the other robots' rims). */
    Vec2[] getObstacles(long timestamp);

    void setObstacleMaxRange(double range);

    /** Not supported by the hosted robot: the simulator places robots. */
    void resetPosition(Vec2 position);

    /** Not supported by the hosted robot: the simulator places robots. */
    void resetSteerHeading(double heading);

    TBDictionary getDictionary();

    void setDictionary(TBDictionary dictionary);

    Color getForegroundColor();

    Color getBackgroundColor();

    void quit();
}
