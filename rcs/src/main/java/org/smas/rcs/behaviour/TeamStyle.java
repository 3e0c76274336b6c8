package org.smas.rcs.behaviour;

/**
 * How a team plays. Both styles run the same behaviour classes; they differ in whether the coach is heard
 * (and hence passing, catching, assisting and role changes) and in a few shooting parameters.
 */
public enum TeamStyle {
    /** The project's RCS behaviours (DESIGN.md §5); uncoached it is the baseline team. */
    SMAS(true, 1.0),
    /**
     * The DMod-style heuristic opponent: TeamBots DTeam roles by player number, fuzzy avoidance, no passing,
     * deaf to instructions, shoots from under 0.9 units like DTeam.
     */
    DMOD(false, 0.9);

    private final boolean followsCoach;
    private final double shootRange;

    TeamStyle(boolean followsCoach, double shootRange) {
        this.followsCoach = followsCoach;
        this.shootRange = shootRange;
    }

    /** Whether coach instructions change what the robot does. */
    public boolean followsCoach() {
        return followsCoach;
    }

    /** Largest ball-to-goal distance from which a robot shoots. */
    public double shootRange() {
        return shootRange;
    }
}
