package org.smas.sim.world;

import org.smas.geom.Field;

/** The TeamBots GolfBall: rolls with constant deceleration and bounces (ref/teambots/FACTS.md, "Ball"). */
public final class GolfBall {
    /** Ball radius (FACTS "ball radius 0.02"). */
    public static final double RADIUS = Field.BALL_RADIUS;
    /** Rolling deceleration, m/s² (FACTS "Constant deceleration 0.10 m/s²"). */
    public static final double DECELERATION = 0.10;
    /**
     * The ball touches a robot when its centre comes within this of the robot centre: TeamBots tests the ball
     * centre against the robot disc (FACTS "within 0.06 of a robot centre", dribbling "out to 0.06").
     */
    public static final double ROBOT_CONTACT = SocSmall.RADIUS;
    /** Each push or kick turns the new direction counter-clockwise by uniform [0, this) rad (FACTS "Noise ball"). */
    public static final double NOISE_MAX = 0.1;
    /** Without a goal for this long the ball returns to the centre (FACTS "Shot clock 60 s"). */
    public static final double SHOT_CLOCK_SECONDS = 60;
    /** Step length the stuck-ball rule was written for (FACTS "the soccer description uses 50 ms"). */
    public static final double STUCK_RULE_STEP = 0.05;
    /** Per original step: avg ← this·avg + |displacement| (FACTS "Stuck ball"). */
    public static final double STUCK_DECAY = 0.9;
    /** Per original step: the ball is stuck when avg drops below this (FACTS "Stuck ball"). */
    public static final double STUCK_THRESHOLD = 0.01;

    /**
     * A ball put back in play is given this long before the stuck rule can fire (FACTS: the rule fires "about
     * 0.5 s after stopping"); without it a ball pushed from rest would count as stuck at short steps.
     */
    public static final double STUCK_GRACE_SECONDS = 0.5;

    private GolfBall() {
    }
}
