package org.smas.rcs.behaviour;

import org.smas.geom.Field;
import org.smas.geom.Vec2;

/**
 * Sweeper (role 7, handed out by the coach): nearest teammate to the ball → drive the ball; else stand goal-side
 * of the ball on its line to our goal centre, {@link #DISTANCE} from the ball, never deeper than {@link #DEEPEST_X}
 * and never further up than {@link #MAX_X}, with avoidance.
 *
 * <p>Why: a robot dribbling at top speed cannot be caught from behind (every robot has the same top speed), so a
 * backup that holds just behind the ball is passed by a counter-attack and runs beside it to our goal. The sweeper
 * waits on the dribbler's way instead: the ball runs into it, and then it is the nearest and drives it back.
 *
 * <p>It stays in our half because the referee does not wait: a ball stuck for half a second, or a minute without a
 * goal, goes back to the centre spot with every robot where it stands (ten times a match here), and their
 * center waits near it. Followed up to their goal, the sweeper left that ball to them: in 20 matches 17 of their
 * 47 goals came within 12 s of such a restart. Kept behind x = −0.4 it meets those restarts and their counters:
 * on seeds 7001–7200 (10 minutes) 269 goals against instead of 533, goal difference +1.40 a match; +1.51 on
 * 6001–6100; at −0.2 and −0.6, +0.98 and +1.37 (docs/COACHING.md).
 */
final class Sweeper extends HoldingRole {
    /** How far goal-side of the ball the sweeper stands. */
    static final double DISTANCE = 0.6;
    /** Never deeper than this (team-relative x): the goal area is the goalie's. */
    static final double DEEPEST_X = -1.15;
    /** Never further up than this (team-relative x): the restarts at the centre spot find it. */
    static final double MAX_X = -0.4;
    /** The spot stays at least this far from our goal centre along the ball's line (the goalie stands there). */
    static final double GOAL_CLEARANCE = 0.2;

    Sweeper(DriveBall driveBall, ObstacleAvoidance avoidance) {
        super(driveBall, avoidance);
    }

    /** Where the sweeper waits for a ball at {@code ball} (team-relative); beyond {@link #MAX_X} it holds there. */
    @Override
    Vec2 spot(Vec2 ball) {
        Vec2 toGoal = Field.WEST_GOAL.minus(ball);
        double d = Math.min(DISTANCE, Math.max(0, toGoal.r() - GOAL_CLEARANCE));
        Vec2 spot = ball.plus(toGoal.withLength(d));
        double x = Math.max(DEEPEST_X, Math.min(MAX_X, spot.x()));
        return x == spot.x() ? spot : new Vec2(x, spot.y());
    }
}
