package org.smas.rcs.behaviour;

import org.smas.geom.Angles;
import org.smas.geom.BallTrack;
import org.smas.geom.Vec2;

/**
 * Pass to a teammate (instruction {@code ID me 3 r}). The bearing is the ball→receiver bearing corrected by
 * {@link PassAngleControl} (Equation 3); the aim point lies on it at 0.66 of the ball–receiver distance. Close
 * to the ball and behind it within {@link #PASS_WINDOW} of that bearing: line up (the point behind the ball on
 * the line from the aim point), run through the ball and kick once my heading is within the pass tolerance.
 * Otherwise — or while the receiver is farther than {@link PassAngleControl#MAX_PASS} from the ball — keep driving
 * the ball until the pass lines up (a goalie keeps guarding instead). An order makes at most one kick: when the
 * ball is not seen leaving soon after it, the pass is over. So is an order whose receiver has come nearer the ball
 * than {@link #MIN_KICK_DISTANCE} before the kick: that is no pass any more.
 *
 * <p>The coach plans a pass only outside shooting range, with me already behind the ball on the pass line; a
 * dribbled ball enters shooting range within a few frames, so I do not test the range again (I used to, and then
 * kept driving: half the planned passes were never kicked, the ball was dribbled up to the receiver instead).
 */
final class Pass {
    /**
     * Largest heading error for the pass kick (the ball leaves along my heading). 16°, not the 7.5° a shot needs:
     * the receiver runs onto the ball's actual line ({@link BallInterception}), while each push of a dribble turns
     * the ball a little, so a tighter aim is met only after many frames of pushing, and meanwhile the ball is
     * dribbled on, up to the receiver or into an opponent (7.5° left most lined-up frames without a kick; at 12°
     * 212 of 507 passes planned against DMod were never kicked). With {@link #LINED_UP} 14°, tuned on seeds
     * 30001–30080 and 40001–40100: 5.5 passes kicked a match instead of 3.8 against DMod, as many completed, and
     * the same wins against each of our TeamBots teams (docs/PASSES.md, "A looser pass kick").
     */
    static final double KICK_TOLERANCE = Math.toRadians(16);
    /** A pass lines up a little tighter than the kick's tolerance before it touches the ball. */
    static final double LINED_UP = Math.toRadians(14);
    /** An opponent this close to the ball, and nearer than any of us, has taken it: the pass is off. */
    static final double LOST_REACH = 2 * org.smas.geom.Field.ROBOT_RADIUS;

    /**
     * The pass is taken only from behind the ball: when my bearing to the ball is within this of the pass
     * bearing. Otherwise I keep driving the ball (the attack goes on) until the pass lines up or the order
     * runs out — stopping to walk round the ball under pressure loses it.
     */
    static final double PASS_WINDOW = Math.PI / 5;
    /**
     * No pass kick to a receiver nearer the ball than this (centre distances): I drove the ball up to it meanwhile,
     * and a kick from there hits whoever stands at the receiver (their goalie, beside our blocker). Measured against
     * DMod (seeds 30001–30100): all 61 passes kicked from less than 0.3 failed, 4 of 4 from 0.3–0.4 too, all 389
     * from 0.4 or more arrived; 0.4 cost more goals and passes than 0.3 (docs/PASSES.md, "Open passes").
     */
    static final double MIN_KICK_DISTANCE = 0.3;

    private final BallControl ballControl;
    private final PassAngleControl passAngle;
    private final DriveBall driveBall;
    private final Goalie goalie;
    /** Frames after the kick by which the ball must be seen leaving (the kick acts on the next tick). */
    static final int KICK_SEEN_FRAMES = 3;

    private boolean kickSent;
    private boolean kicked;
    private int sinceKick;
    private boolean passKick;

    Pass(BallControl ballControl, PassAngleControl passAngle, DriveBall driveBall, Goalie goalie) {
        this.ballControl = ballControl;
        this.passAngle = passAngle;
        this.driveBall = driveBall;
        this.goalie = goalie;
    }

    /** Whether the ball left after my kick (the pass was made, not abandoned). */
    boolean kicked() {
        return kicked;
    }

    /** A new pass order starts. */
    void start() {
        kickSent = false;
        kicked = false;
        sinceKick = 0;
    }

    /**
     * One frame of the pass to {@code receiverId}. Returns true when the pass is over (kicked, the receiver is not
     * in view, or an opponent took the ball) and the robot should go back to its role.
     */
    boolean act(WorldView w, int receiverId, boolean isGoalie, Move out) {
        passKick = false;
        // a ball faster than any push after my kick has left: the pass is made
        if (kickSent && w.ballVelocity().r() > BallTrack.KICKED_SPEED) {
            kicked = true;
            return true;
        }
        // one order, one kick: a kick the ball did not leave on (blocked at once) ends the pass, it is not repeated
        if (kickSent && ++sinceKick > KICK_SEEN_FRAMES) {
            return true;
        }
        int i = w.teammateIndex(receiverId);
        if (i < 0 || (!kickSent && w.opponentHasBall(LOST_REACH))) {
            return true;
        }
        if (!kickSent && w.ballAbs().distance(w.teammateAbs(i)) < MIN_KICK_DISTANCE) {
            return true;
        }
        Vec2 aim = passAngle.aimPoint(w, w.ballAbs(), w.teammateAbs(i));
        double bearing = aim.minus(w.ballAbs()).t();
        if (!kickSent && (w.ball().r() > BallControl.CLOSE || !PassAngleControl.inRange(w.ballAbs(), w.teammateAbs(i))
                || Math.abs(Angles.normalize(bearing - w.ball().t())) > PASS_WINDOW)) {
            // not lined up yet, or too far: the goalie guards its goal, anyone else keeps the attack going
            if (isGoalie) {
                goalie.act(w, out);
            } else {
                driveBall.act(w, out);
            }
            return false;
        }
        boolean pushing = ballControl.dribble(w, bearing, LINED_UP, out);
        out.kick = pushing && BallControl.ballAtKicker(w)
                && Math.abs(Angles.normalize(w.heading() + BallControl.KICK_BIAS - bearing)) < KICK_TOLERANCE;
        kickSent |= out.kick;
        passKick = out.kick;
        return false;
    }

    /** Whether this frame's command is the pass kick (not a shot or push of the drive it falls back on). */
    boolean passKick() {
        return passKick;
    }
}
