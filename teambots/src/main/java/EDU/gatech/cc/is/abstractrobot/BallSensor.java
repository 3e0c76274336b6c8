package EDU.gatech.cc.is.abstractrobot;

import EDU.gatech.cc.is.util.Vec2;

/** The ball, and whether a goal was just scored. */
public interface BallSensor {
    /** Egocentric vector to the ball's centre; a new object each call. */
    Vec2 getBall(long timestamp);

    /** +1 in the step after this team scored, −1 after it conceded, else 0. */
    int getJustScored(long timestamp);
}
