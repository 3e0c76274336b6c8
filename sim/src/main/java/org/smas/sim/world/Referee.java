package org.smas.sim.world;

import org.smas.geom.BallPhysics;

import org.smas.geom.Field;
import org.smas.protocol.Side;

/**
 * The rules around the bodies (DESIGN.md §3.1–3.4): goals between the posts and the kick-off after them,
 * the shot clock and the stuck-ball reset, each scaled from TeamBots' 50 ms step to this match's step.
 */
public final class Referee {
    /** What {@link #judge} saw in the last step. */
    public enum Call { PLAY_ON, WEST_SCORES, EAST_SCORES, SHOT_CLOCK_RESET, STUCK_BALL_RESET }

    private final double dt;
    private final long shotClockTicks;
    private final double stuckDecay;
    private final double stuckThreshold;
    private final double stuckFresh;

    private int scoreWest;
    private int scoreEast;
    private long ticksSinceReset;
    private double stuckAverage;

    public Referee(double dt) {
        if (!(dt > 0)) {
            throw new IllegalArgumentException("step must be positive: " + dt);
        }
        this.dt = dt;
        this.shotClockTicks = Math.round(BallPhysics.SHOT_CLOCK_SECONDS / dt);
        // same decay per second and same speed threshold as the 50 ms rule
        double stepsRatio = dt / GolfBall.STUCK_RULE_STEP;
        this.stuckDecay = StrictMath.pow(GolfBall.STUCK_DECAY, stepsRatio);
        this.stuckThreshold = GolfBall.STUCK_THRESHOLD * (1 - GolfBall.STUCK_DECAY) * stepsRatio / (1 - stuckDecay);
        this.stuckFresh = stuckThreshold / StrictMath.pow(stuckDecay, GolfBall.STUCK_GRACE_SECONDS / dt);
        restartClocks();
    }

    /** Sets up the opening kick-off: a toss from the seeded stream decides who kicks off first (decided: not always west). */
    public void openMatch(World world) {
        KickOff.place(world, world.toss());
        restartClocks();
    }

    /** Applies the rules after a world step; at most one call per step. */
    public Call judge(World world) {
        double bx = world.ballX();
        if (Math.abs(world.ballY()) < Field.GOAL_HALF_WIDTH && Math.abs(bx) > Field.HALF_LENGTH) {
            Side scorer = bx > 0 ? Side.WEST : Side.EAST;
            if (scorer == Side.WEST) {
                scoreWest++;
            } else {
                scoreEast++;
            }
            // the team scored against kicks off
            KickOff.place(world, scorer.other());
            restartClocks();
            return scorer == Side.WEST ? Call.WEST_SCORES : Call.EAST_SCORES;
        }
        ticksSinceReset++;
        if (ticksSinceReset >= shotClockTicks) {
            world.placeBall(0, 0);
            restartClocks();
            return Call.SHOT_CLOCK_RESET;
        }
        stuckAverage = stuckDecay * stuckAverage + world.ballTravel();
        if (stuckAverage < stuckThreshold) {
            boolean alreadyCentred = world.ballX() == 0 && world.ballY() == 0
                    && world.ballVx() == 0 && world.ballVy() == 0;
            world.placeBall(0, 0);
            restartClocks();
            return alreadyCentred ? Call.PLAY_ON : Call.STUCK_BALL_RESET;
        }
        return Call.PLAY_ON;
    }

    private void restartClocks() {
        ticksSinceReset = 0;
        stuckAverage = stuckFresh;
    }

    public int scoreWest() {
        return scoreWest;
    }

    public int scoreEast() {
        return scoreEast;
    }

    public double dt() {
        return dt;
    }

    /** Threshold of the stuck-ball average at this step length. */
    double stuckThreshold() {
        return stuckThreshold;
    }
}
