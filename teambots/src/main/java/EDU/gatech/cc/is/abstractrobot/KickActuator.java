package EDU.gatech.cc.is.abstractrobot;

/** The kicker. */
public interface KickActuator {
    /** True when the ball's centre is within KICKER_SPOT_RADIUS of the kicker spot. */
    boolean canKick(long timestamp);

    /** Kicks the ball along the robot's heading (the simulator checks the reach). */
    void kick(long timestamp);
}
