package org.smas.rcs.behaviour;

import org.smas.geom.Angles;
import org.smas.geom.Vec2;

/**
 * Pass to a teammate (instruction {@code ID me 3 r}). The bearing is the ball→receiver bearing corrected by
 * {@link PassAngleControl} (Equation 3); the aim point lies on it at 0.66 of the ball–receiver distance. Lined
 * up behind the ball on that bearing → run through the ball and kick once my heading is within the pass
 * tolerance; else move to the point behind the ball on the line from the aim point.
 */
final class Pass {
    /** Largest heading error for the pass kick (the ball leaves along my heading). */
    static final double KICK_TOLERANCE = Math.PI / 24;
    /** A pass lines up tighter than a dribble before it touches the ball. */
    static final double LINED_UP = Math.PI / 16;
    /** A ball faster than this after my kick has left: the pass is made (pushing moves it at ≤ 0.3). */
    static final double KICKED_SPEED = 0.38;
    /** An opponent this close to the ball, and nearer than any of us, has taken it: the pass is off. */
    static final double LOST_REACH = 2 * org.smas.geom.Field.ROBOT_RADIUS;

    private final BallControl ballControl;
    private final PassAngleControl passAngle;
    private boolean kickSent;
    private boolean kicked;

    Pass(BallControl ballControl, PassAngleControl passAngle) {
        this.ballControl = ballControl;
        this.passAngle = passAngle;
    }

    /** Whether the ball left after my kick (the pass was made, not abandoned). */
    boolean kicked() {
        return kicked;
    }

    /** A new pass order starts. */
    void start() {
        kickSent = false;
        kicked = false;
    }

    /**
     * One frame of the pass to {@code receiverId}. Returns true when the pass is over (kicked, the receiver is not
     * in view, or an opponent took the ball) and the robot should go back to its role.
     */
    boolean act(WorldView w, int receiverId, Move out) {
        if (kickSent && w.ballVelocity().r() > KICKED_SPEED) {
            kicked = true;
            return true;
        }
        int i = w.teammateIndex(receiverId);
        if (i < 0 || (!kickSent && w.opponentHasBall(LOST_REACH))) {
            return true;
        }
        Vec2 aim = passAngle.aimPoint(w, w.ballAbs(), w.teammateAbs(i));
        double bearing = aim.minus(w.ballAbs()).t();
        boolean pushing = ballControl.dribble(w, bearing, LINED_UP, out);
        out.kick = pushing && BallControl.ballAtKicker(w)
                && Math.abs(Angles.normalize(w.heading() + BallControl.KICK_BIAS - bearing)) < KICK_TOLERANCE;
        kickSent |= out.kick;
        return false;
    }
}
