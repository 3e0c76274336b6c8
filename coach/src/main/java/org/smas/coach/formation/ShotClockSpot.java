package org.smas.coach.formation;

import java.util.function.IntPredicate;
import org.smas.coach.world.WorldModel;
import org.smas.geom.BallPhysics;
import org.smas.protocol.ObjectIds;

/**
 * Somebody at the centre spot when the shot clock runs out. A game that goes a minute without a goal or a restart
 * puts the ball back at the centre (the shot clock, TeamBots' rule), and so does a ball that stops; the robots
 * stay where they are, so the nearest one to the centre then has the ball. Against teams that crowd the ball
 * (every field player of FastBreak, ManMarking's markers round ours) that minute passes in a scramble far from the
 * centre, and nobody stands there. So shortly before the clock runs out one of our field players (not the goalie,
 * not the one nearest the ball) is sent to a spot just on our side of the centre, facing their goal, and keeps it
 * until the ball is back at the centre. It then plays the ball, being the nearest.
 *
 * <p>The clock is read from the frames: the last restart is the last frame whose ball jumped to the centre (a
 * kick-off after a goal, the shot clock, a stopped ball). Spots are team-relative. Decision thread only.
 */
public final class ShotClockSpot {
    /** The shot clock in frames, at 40 frames a second. */
    static final long CLOCK_FRAMES = Math.round(BallPhysics.SHOT_CLOCK_SECONDS * 40);
    /** Frames before the clock runs out when a player is sent: time to cross half the field at 0.3 units/s. */
    static final long LEAD_FRAMES = 8 * 40;
    /** The spot, team-relative: just on our side of the centre, so the ball is in front of the player. */
    public static final double SPOT_X = -0.12;
    public static final double SPOT_Y = 0;
    /** A ball this far from the centre needs somebody sent there. */
    static final double FAR = 0.5;
    /** A ball this near the centre, having been at least {@link #JUMP} from it a frame before, was put there. */
    static final double CENTRED = 0.02;
    static final double JUMP = 0.2;
    /** The spot is sent again this often (a robot forgets a spot after 80 frames). */
    static final int RENEW_FRAMES = 40;

    private long restartFrame;
    private double lastBallX = Double.NaN;
    private double lastBallY;
    private int holder = -1;
    private long sentAt;

    /**
     * Updates on running frame {@code n}; marks in {@code instruct} the slots to tell (a new holder, a renewed
     * spot, a holder released). The clock is kept on every frame; somebody is sent only while {@code wanted}.
     * {@code eligible} says which slots may hold the spot: field players who drive the ball when nearest to it
     * (not the goalie, not the blocker), with a permit and no part in a pass.
     */
    public void update(WorldModel world, long n, boolean wanted, IntPredicate eligible, boolean[] instruct) {
        double bx = world.ballX(), by = world.ballY();
        boolean restarted = Double.isNaN(lastBallX) || (square(bx) + square(by) < CENTRED * CENTRED
                && square(lastBallX) + square(lastBallY) > JUMP * JUMP);
        lastBallX = bx;
        lastBallY = by;
        if (restarted) {
            restartFrame = n;
            release(instruct);
            return;
        }
        if (holder >= 0 && (!wanted || !eligible.test(holder))) {
            release(instruct);
        }
        boolean clockRunningOut = n - restartFrame >= CLOCK_FRAMES - LEAD_FRAMES;
        if (wanted && holder < 0 && clockRunningOut && square(bx) + square(by) > FAR * FAR) {
            holder = choose(world, eligible);
            if (holder >= 0) {
                instruct[holder] = true;
                sentAt = n;
            }
        } else if (holder >= 0 && n - sentAt >= RENEW_FRAMES) {
            instruct[holder] = true;
            sentAt = n;
        }
    }

    /** Whether the player in {@code slot} holds the centre spot. */
    public boolean holds(int slot) {
        return slot == holder;
    }

    public void reset() {
        restartFrame = 0;
        lastBallX = Double.NaN;
        holder = -1;
    }

    private void release(boolean[] instruct) {
        if (holder >= 0) {
            instruct[holder] = true; // its instruction without the spot ends it on the robot
            holder = -1;
        }
    }

    /** The eligible player nearest the spot, leaving out our nearest to the ball. */
    private static int choose(WorldModel world, IntPredicate eligible) {
        int atBall = world.ourNearestToBall();
        int best = -1;
        double bestD = Double.MAX_VALUE;
        for (int s = 0; s < ObjectIds.TEAM_SIZE; s++) {
            if (s == atBall || !world.ourKnown(s) || !eligible.test(s)) {
                continue;
            }
            double d = world.ourDistance2(s, SPOT_X, SPOT_Y);
            if (d < bestD) {
                bestD = d;
                best = s;
            }
        }
        return best;
    }

    private static double square(double v) {
        return v * v;
    }
}
