package org.smas.rcs.behaviour;

import org.smas.geom.Vec2;

/**
 * Forward (role 8, handed out by the coach): nearest teammate to the ball → drive the ball; else lead the attack
 * {@link #AHEAD} in front of the ball on the ball's own line across the field (the ball's y), never deeper than
 * {@link #MIN_X} nor further up than {@link #MAX_X}, with avoidance.
 *
 * <p>Why: the center waits behind the ball, where it only ever trails the play. Just ahead of the ball the forward
 * runs in front of our dribbler at the same speed, in the way of the opponents that come to meet it, and whenever
 * the dribble pushes the ball into it, it is the carrier already behind the ball on the way up. The distance is
 * measured, not derived: on seeds 1101–1300 (10 minutes) 0.25–0.30 ahead gained 1.3–1.9 goals a match over the
 * center, 0.2 lost 1.8 (the forward then gets in our dribbler's way) and 0.35 or more gained little; 0.35 on the
 * ball's line lost 1.4 (seeds 6001–6100, passes at 0 s). The line is measured too: at the ball's y rather than at
 * half of it on the far side it gained nothing that held by itself (+0.28, +0.81, +0.22 goals a match on three
 * tuning ranges, −1.41 on the report seeds), but it makes the coach's passes cheaper: its body stands in the risky
 * lanes (docs/COACHING.md, docs/PASSES.md).
 */
final class Forward extends HoldingRole {
    /** How far ahead of the ball (along x) the forward waits. */
    static final double AHEAD = 0.28;
    /** Never deeper than this (team-relative x), like the center. */
    static final double MIN_X = -0.6;
    /** Never further up than this: beyond it stand their goalie and our blocker. */
    static final double MAX_X = 0.9;

    Forward(DriveBall driveBall, ObstacleAvoidance avoidance) {
        super(driveBall, avoidance);
    }

    /** Where the forward waits for a ball at {@code ball} (team-relative): ahead of it on its line. */
    @Override
    Vec2 spot(Vec2 ball) {
        return ahead(ball, AHEAD, MIN_X, MAX_X, ball.y());
    }
}
