package EDU.gatech.cc.is.abstractrobot;

import EDU.gatech.cc.is.util.Vec2;

/** Teammates, opponents and the player number. Readings are cached by timestamp (a stamp 0 reads nobody). */
public interface KinSensor {
    /** Egocentric vectors to the near rim of every other robot of the team, in ascending id; a new array. */
    Vec2[] getTeammates(long timestamp);

    /** Egocentric vectors to the near rim of every opponent; the same array until the next reading. */
    Vec2[] getOpponents(long timestamp);

    /** 0..4 within the team; 0 is the goalie by convention. */
    int getPlayerNumber(long timestamp);

    void setKinMaxRange(double range);
}
