package org.smas.sim.world;

import org.smas.geom.Field;

/** The TeamBots GolfBall: rolls with constant deceleration and bounces (DESIGN.md §3.4). */
final class GolfBall {
    /** Ball radius (DESIGN.md §3: ball radius 0.02). */
    public static final double RADIUS = Field.BALL_RADIUS;
    /** Rolling deceleration, m/s² (DESIGN.md §3.4: constant deceleration 0.10 m/s²). */
    public static final double DECELERATION = 0.10;
    /**
     * The ball touches a robot when its centre comes within this of the robot centre: TeamBots tests the ball
     * centre against the robot disc (DESIGN.md §3.4: within 0.06 of a robot centre; §3.3, dribbling: out to 0.06).
     */
    public static final double ROBOT_CONTACT = SocSmall.RADIUS;
    /** Each push or kick turns the new direction counter-clockwise by uniform [0, this) rad (DESIGN.md §3.4, noise). */
    public static final double NOISE_MAX = 0.1;
    /** Step length the stuck-ball rule was written for (DESIGN.md §3: the original steps every 50 ms). */
    public static final double STUCK_RULE_STEP = 0.05;
    /** Per original step: avg ← this·avg + |displacement| (DESIGN.md §3.4, stuck ball). */
    public static final double STUCK_DECAY = 0.9;
    /** Per original step: the ball is stuck when avg drops below this (DESIGN.md §3.4, stuck ball). */
    public static final double STUCK_THRESHOLD = 0.01;

    /**
     * A ball put back in play is given this long before the stuck rule can fire (DESIGN.md §3.4: the rule fires "about
     * 0.5 s after stopping"); without it a ball pushed from rest would count as stuck at short steps.
     */
    public static final double STUCK_GRACE_SECONDS = 0.5;

    private GolfBall() {
    }
}
