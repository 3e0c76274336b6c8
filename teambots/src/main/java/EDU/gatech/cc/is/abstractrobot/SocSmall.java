package EDU.gatech.cc.is.abstractrobot;

import EDU.gatech.cc.is.communication.Transceiver;

/**
 * The SoccerBots robot a team's control system drives. It declares only constants: the methods live in the
 * super-interfaces, where old binaries look for them.
 */
public interface SocSmall extends SimpleInterface, KinSensor, KickActuator, GoalSensor, BallSensor, Transceiver {
    /** Robot radius, m. */
    double RADIUS = 0.06;
    /** Top speed (the default base speed), m/s. */
    double MAX_TRANSLATION = 0.30;
    /** Kick reach around the kicker spot, m. */
    double KICKER_SPOT_RADIUS = 0.02;
    /** Ball speed a kick gives, m/s. */
    double KICKER_SPEED = 0.50;
    /** Turn-rate limit, rad/s. */
    double MAX_STEER = 2 * Math.PI;
}
