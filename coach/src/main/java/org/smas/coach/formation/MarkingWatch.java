package org.smas.coach.formation;

import org.smas.coach.world.WorldModel;
import org.smas.protocol.ObjectIds;

/**
 * Whether the opponents mark our players man to man: the share, since kick-off, of our field players away from the
 * ball that have an opponent within {@link #MARKED} on their goal's side (between ours and their goal, where a marker
 * stands). Read from recorded matches after the first minute (10 min, seeds 30001–30019): 0.42–0.91 against the
 * ManMarking TeamBots team (0.69–0.91 at its highest in each match), at most 0.49 against FastBreak, 0.39 against
 * PackedDefence, 0.43 against DMod. A share over a shorter window does not separate them: FastBreak's forwards
 * crowd our goal for half a minute at a time. Decision thread only.
 */
public final class MarkingWatch {
    /** An opponent this close (centre distance) marks one of ours. */
    static final double MARKED = 0.25;
    /** Players this close to the ball are playing it, not being marked. */
    static final double AT_BALL = 0.3;
    /** Running frames before the watch says anything: a minute at 40 frames a second. */
    static final int FIRST_FRAMES = 2400;
    /** Marking above this switches on, below {@link #OFF} off again (hysteresis). */
    static final double ON = 0.6;
    static final double OFF = 0.5;

    private double shares;
    private long frames;
    private boolean marking;

    /** Takes in one running frame; {@code goalieSlot} (ours, −1 for none) is not a field player. */
    public void update(WorldModel world, int goalieSlot) {
        int seen = 0, marked = 0;
        double bx = world.ballX(), by = world.ballY();
        for (int s = 0; s < ObjectIds.TEAM_SIZE; s++) {
            if (s == goalieSlot || !world.ourKnown(s)) {
                continue;
            }
            double x = world.ourX(s), y = world.ourY(s);
            if (square(x - bx) + square(y - by) < AT_BALL * AT_BALL) {
                continue;
            }
            seen++;
            if (markedGoalSide(world, x, y)) {
                marked++;
            }
        }
        if (seen == 0) {
            return;
        }
        shares += (double) marked / seen;
        frames++;
        if (frames >= FIRST_FRAMES) {
            double share = shares / frames;
            marking = marking ? share > OFF : share > ON;
        }
    }

    /** Whether the opponents mark man to man, as far as the watch has seen. */
    public boolean marking() {
        return marking;
    }

    public void reset() {
        shares = 0;
        frames = 0;
        marking = false;
    }

    /** Whether an opponent stands within {@link #MARKED} of (x, y), nearer their goal line (team-relative x). */
    private static boolean markedGoalSide(WorldModel world, double x, double y) {
        for (int o = 0; o < ObjectIds.TEAM_SIZE; o++) {
            if (world.theirKnown(o) && world.theirX(o) > x
                    && square(world.theirX(o) - x) + square(world.theirY(o) - y) < MARKED * MARKED) {
                return true;
            }
        }
        return false;
    }

    private static double square(double v) {
        return v * v;
    }
}
