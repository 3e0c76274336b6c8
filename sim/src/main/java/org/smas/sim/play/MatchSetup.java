package org.smas.sim.play;

import org.smas.protocol.Side;

/**
 * Everything that decides how a match unfolds, given the remote robots' commands: what a log header records
 * and a replay needs.
 *
 * @param seed     seed of the ball noise
 * @param minutes  match length
 * @param tickMs   fixed step in milliseconds
 * @param west     who plays west
 * @param east     who plays east
 * @param lockstep whether frames announce the lockstep clock
 */
public record MatchSetup(long seed, double minutes, int tickMs, TeamKind west, TeamKind east, boolean lockstep) {

    public static final double DEFAULT_MINUTES = 60;
    public static final int DEFAULT_TICK_MS = 25;

    public MatchSetup {
        if (!(minutes > 0) || Double.isInfinite(minutes)) {
            throw new IllegalArgumentException("minutes must be a positive number, got " + minutes);
        }
        if (tickMs < 1 || tickMs > 1000) {
            throw new IllegalArgumentException("tick must be 1..1000 ms, got " + tickMs);
        }
        if (west == null || east == null) {
            throw new IllegalArgumentException("both sides need a team");
        }
        if (Math.round(minutes * 60_000 / tickMs) < 1) {
            throw new IllegalArgumentException("match of " + minutes + " minutes is shorter than one tick");
        }
    }

    public static MatchSetup of(long seed, double minutes, TeamKind west, TeamKind east) {
        return new MatchSetup(seed, minutes, DEFAULT_TICK_MS, west, east, false);
    }

    public double dt() {
        return tickMs / 1000.0;
    }

    public long totalTicks() {
        return Math.round(minutes * 60_000 / tickMs);
    }

    public TeamKind team(Side side) {
        return side == Side.WEST ? west : east;
    }

    public boolean isRemote(int robotId) {
        return team(org.smas.protocol.ObjectIds.sideOf(robotId)) == TeamKind.REMOTE;
    }
}
