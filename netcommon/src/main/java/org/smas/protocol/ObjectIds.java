package org.smas.protocol;

/** Object ids and flags of vision frames: ball 5, west team 6–10, east team 11–15. */
public final class ObjectIds {
    public static final int BALL = 5;
    public static final int WEST_FIRST = 6;
    public static final int WEST_LAST = 10;
    public static final int EAST_FIRST = 11;
    public static final int EAST_LAST = 15;
    public static final int TEAM_SIZE = 5;

    /** Flag of a west (our) robot. */
    public static final int FLAG_OURS = 1;
    /** Flag of an east (opponent) robot. */
    public static final int FLAG_THEIRS = 2;
    /** Flag of the ball. */
    public static final int FLAG_BALL = 3;

    private ObjectIds() {
    }

    public static boolean isRobot(int id) {
        return id >= WEST_FIRST && id <= EAST_LAST;
    }

    public static boolean isValid(int id) {
        return id == BALL || isRobot(id);
    }

    public static Side sideOf(int robotId) {
        if (!isRobot(robotId)) {
            throw new IllegalArgumentException("not a robot id: " + robotId);
        }
        return robotId <= WEST_LAST ? Side.WEST : Side.EAST;
    }

    /** Player number = id mod 5 (TeamBots): 0 is the goalie by convention. */
    public static int playerNumber(int robotId) {
        return robotId % TEAM_SIZE;
    }

    /** The flag a frame gives an object. */
    public static int flagOf(int id) {
        if (id == BALL) {
            return FLAG_BALL;
        }
        return sideOf(id) == Side.WEST ? FLAG_OURS : FLAG_THEIRS;
    }

    public static int firstId(Side side) {
        return side == Side.WEST ? WEST_FIRST : EAST_FIRST;
    }
}
