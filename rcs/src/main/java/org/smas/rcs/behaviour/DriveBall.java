package org.smas.rcs.behaviour;

import org.smas.geom.Field;
import org.smas.geom.Vec2;

/**
 * Drive ball (role 4; also what backup and center do when nearest the ball): get behind the ball and push it
 * towards their goal; kick when the kick would go into their goal mouth and the ball is within the style's
 * shooting range. Out of shooting range the approach aims at the teammate nearest their goal when that one
 * is ahead of the ball (DESIGN.md §5), so the ball travels towards a forward.
 */
final class DriveBall {
    private static final Vec2 THEIR_GOAL = Field.EAST_GOAL;

    private final BallControl ballControl;
    private final double shootRange;

    DriveBall(BallControl ballControl, TeamStyle style) {
        this.ballControl = ballControl;
        this.shootRange = style.shootRange();
    }

    void act(WorldView w, Move out) {
        Vec2 ball = w.ballAbs();
        double toGoal = ball.distance(THEIR_GOAL);
        Vec2 aim = THEIR_GOAL;
        if (toGoal > shootRange) {
            int i = w.teammateNearest(THEIR_GOAL);
            if (i >= 0 && w.teammateAbs(i).x() > ball.x() + 2 * Field.ROBOT_RADIUS) {
                aim = w.teammateAbs(i);
            }
        }
        boolean pushing = ballControl.dribble(w, aim.minus(ball).t(), out);
        out.kick = pushing && toGoal < shootRange && BallControl.ballAtKicker(w)
                && BallControl.rayHitsTheirGoal(ball, w.heading());
    }
}
