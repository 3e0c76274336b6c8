package org.smas.rcs.behaviour;

import org.smas.geom.Field;
import org.smas.geom.Vec2;
import org.smas.protocol.Strategy;

/**
 * Assist (team strategy {@code GS 5 x}; the design left it unfinished). The offside, center and forward players (not
 * the receiver x, not the ball carrier) help the pass to x in one of two ways, decided by each robot alone from the
 * same frame so the team agrees without talking:
 * <ul>
 *   <li><b>screen</b>: the assistant nearest the opponent that threatens x (the opponent nearest x) stands
 *       between that opponent and x, just off the opponent, so it cannot close in on the catch;</li>
 *   <li><b>support</b>: the others get open ahead of x on the far side of the field (0.4 further up, at the
 *       opposite y), ready for the next pass or a rebound.</li>
 * </ul>
 * The goalie and the backup never assist (they stay home in case the pass fails), nor does the ball driver (it
 * keeps after the ball). Assisting the ball carrier itself ({@code GS 5 carrier}, support play) is done by the
 * players the coach gives spots ({@link Support}); the others play their roles. Returns false when this robot is not
 * able to assist, so it plays its role.
 */
final class Assist {
    private static final double R = Field.ROBOT_RADIUS;
    /** Centre distance the screen keeps from the opponent it screens. */
    static final double SCREEN_GAP = 2.3 * R;
    static final double SUPPORT_AHEAD = 0.4;
    static final double SUPPORT_Y = 0.35;
    private static final double MAX_SUPPORT_X = Field.HALF_LENGTH - 0.3;

    /**
     * The standing roles that assist: the blocker and the center or forward. The goalie, the backup and the sweeper
     * stay home (a pass can fail, and then the counter-attack comes); the ball driver keeps after the ball.
     */
    static final int ASSIST_ROLES = (1 << Strategy.OFFSIDE) | (1 << Strategy.CENTER) | (1 << Strategy.FORWARD);

    private final ObstacleAvoidance avoidance;

    Assist(ObstacleAvoidance avoidance) {
        this.avoidance = avoidance;
    }

    boolean act(WorldView w, int receiverId, int role, Move out) {
        int r = w.teammateIndex(receiverId);
        if ((ASSIST_ROLES & (1 << role)) == 0 || r < 0 || w.nearestTeammateToBall()) {
            return false;
        }
        // assisting the ball carrier is support play: the coach names spots (SP), the others play their roles
        if (w.teammateNearest(w.ballAbs()) == r) {
            return false;
        }
        Vec2 receiver = w.teammateAbs(r);
        int threat = w.opponentNearest(receiver);
        if (threat >= 0 && nearestAssistantTo(w, w.opponentAbs(threat), receiverId)) {
            Vec2 opponent = w.opponentAbs(threat);
            Vec2 screen = opponent.plus(receiver.minus(opponent).withLength(SCREEN_GAP));
            Vec2 target = BallControl.clampToField(w, w.fromMe(screen));
            out.set(target.t(), BallControl.arrivalSpeed(target.r()), false);
            return true;
        }
        double y = receiver.y() >= 0 ? -SUPPORT_Y : SUPPORT_Y;
        Vec2 spot = new Vec2(Math.min(receiver.x() + SUPPORT_AHEAD, MAX_SUPPORT_X), y);
        Vec2 target = BallControl.clampToField(w, w.fromMe(spot));
        avoidance.goTo(w, target, BallControl.arrivalSpeed(target.r()), out);
        return true;
    }

    /**
     * Whether I am the assistant nearest to {@code point}: assistants are the teammates other than the
     * receiver, the ball carrier and the robot nearest our goal (taken to be the goalie). Ties go to the lower id.
     */
    private static boolean nearestAssistantTo(WorldView w, Vec2 point, int receiverId) {
        int carrier = w.teammateNearest(w.ballAbs());
        int keeper = w.teammateNearest(Field.WEST_GOAL);
        double mine = w.me().minus(point).r2();
        for (int i = 0, n = w.teammateCount(); i < n; i++) {
            if (i == carrier || i == keeper || w.teammateId(i) == receiverId) {
                continue;
            }
            double d = w.teammateAbs(i).minus(point).r2();
            if (d < mine || (d == mine && w.teammateId(i) < w.myId())) {
                return false;
            }
        }
        return true;
    }
}
