package org.smas.rcs.behaviour;

import org.smas.protocol.CoachInstruction;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.PlayerInstruction;
import org.smas.protocol.Side;
import org.smas.protocol.Strategy;
import org.smas.protocol.SupportSpot;
import org.smas.protocol.TeamStrategy;

/**
 * What the coach told this robot: a standing role, plus the temporary orders pass, catch and assist, which
 * run out after a number of frames (or when done) and fall back to the standing role. A pass order also ends when
 * the coach calls it off: a role for me, another order, or the team strategy none ({@code GS 0 0}).
 */
final class Orders {
    /** Frames a pass order lasts at most (1.5 s): a pass not made by then is given up, the carrier plays on. */
    static final int PASS_FRAMES = 60;
    /** Frames a catch order lasts at most (4 s: the pass may take a while to be kicked, then to roll). */
    static final int CATCH_FRAMES = 160;
    /** Frames an assist order lasts unless renewed or cancelled (2 s). */
    static final int ASSIST_FRAMES = 80;
    /** Frames a support spot lasts unless renewed or cancelled (2 s): the coach moves spots as play moves. */
    static final int SUPPORT_FRAMES = 80;

    private final int myId;
    private final Side side;
    private int role;
    private int passTo;
    private int passFrames;
    private int catchFrom;
    private int catchFrames;
    private int assistOf;
    private int assistFrames;
    private double spotX;
    private double spotY;
    private int spotFrames;
    /** The receiver of the pass I made, until the coach tells me something else (it re-sends orders). */
    private int madePassTo;
    /** The passer whose pass I caught, until the coach tells me something else. */
    private int caughtFrom;

    Orders(int myId) {
        this.myId = myId;
        this.side = ObjectIds.sideOf(myId);
        newGame();
    }

    /**
     * A game set up anew: the initial role and no orders, as a robot just started has. (The coach starts its
     * game over too; a pass made in the last game must not block the same pass in this one.)
     */
    void newGame() {
        role = Strategy.initialRole(myId);
        passTo = 0;
        passFrames = 0;
        catchFrom = 0;
        catchFrames = 0;
        assistOf = 0;
        assistFrames = 0;
        spotFrames = 0;
        madePassTo = 0;
        caughtFrom = 0;
    }

    /** What an instruction started. */
    enum Started { NOTHING, PASS, CATCH }

    /** Takes what concerns me from an instruction; says whether a new pass or catch order started. */
    Started apply(CoachInstruction instruction) {
        Started started = Started.NOTHING;
        TeamStrategy team = instruction.team();
        if (team != null) {
            if (team.strategy() == Strategy.TEAM_ASSIST && isTeammate(team.object())) {
                assistOf = team.object();
                assistFrames = ASSIST_FRAMES;
            } else if (team.strategy() == Strategy.TEAM_NONE) {
                // how the coach ends a pass: a pass order not yet kicked is called off with it
                assistFrames = 0;
                spotFrames = 0;
                passFrames = 0;
            }
        }
        SupportSpot spot = instruction.spotFor(myId);
        if (spot != null) {
            spotX = spot.x();
            spotY = spot.y();
            spotFrames = SUPPORT_FRAMES;
        }
        PlayerInstruction mine = instruction.forRobot(myId);
        if (mine == null) {
            return started;
        }
        if (spot == null) {
            spotFrames = 0; // my instruction without a spot: support is over for me
        }
        int s = mine.strategy();
        if (s != Strategy.PASS) {
            madePassTo = 0;
        }
        if (s != Strategy.CATCH_PASS) {
            caughtFrom = 0;
        }
        switch (s) {
            case Strategy.PASS -> {
                // a re-sent order for the pass already made is not a new pass
                if (isTeammate(mine.object()) && mine.object() != myId && mine.object() != madePassTo) {
                    if (passFrames == 0 || passTo != mine.object()) {
                        started = Started.PASS;
                    }
                    passTo = mine.object();
                    passFrames = PASS_FRAMES;
                    catchFrames = 0;
                }
            }
            case Strategy.CATCH_PASS -> {
                if (isTeammate(mine.object()) && mine.object() != myId && mine.object() != caughtFrom) {
                    if (catchFrames == 0 || catchFrom != mine.object()) {
                        started = Started.CATCH;
                    }
                    catchFrom = mine.object();
                    catchFrames = CATCH_FRAMES;
                    passFrames = 0;
                }
            }
            case Strategy.GOALIE -> {
                // guarding the goal beats any temporary order
                role = Strategy.GOALIE;
                passFrames = 0;
                catchFrames = 0;
                spotFrames = 0;
            }
            case Strategy.BACKUP, Strategy.OFFSIDE, Strategy.DRIVE_BALL, Strategy.CENTER, Strategy.SWEEPER,
                 Strategy.FORWARD -> {
                // the coach tells a passer its role only once the pass is over: a pass order not kicked yet is
                // called off (it used to stand for its 60 frames, and the robot then kicked a pass no one expected)
                role = s;
                passFrames = 0;
            }
            default -> {
                // unknown codes are ignored: a newer coach may know more roles
            }
        }
        return started;
    }

    /** Counts one frame off the temporary orders. */
    void tick() {
        if (passFrames > 0 && --passFrames == 0) {
            madePassTo = passTo;
        }
        if (catchFrames > 0) {
            catchFrames--;
        }
        if (assistFrames > 0) {
            assistFrames--;
        }
        if (spotFrames > 0) {
            spotFrames--;
        }
    }

    private boolean isTeammate(int id) {
        return ObjectIds.isRobot(id) && ObjectIds.sideOf(id) == side;
    }

    int role() {
        return role;
    }

    boolean passing() {
        return passFrames > 0;
    }

    int passTo() {
        return passTo;
    }

    void passDone() {
        passFrames = 0;
        madePassTo = passTo;
    }

    boolean catching() {
        return catchFrames > 0;
    }

    int catchFrom() {
        return catchFrom;
    }

    void catchDone() {
        catchFrames = 0;
        caughtFrom = catchFrom;
    }

    boolean assisting() {
        return assistFrames > 0 && assistOf != myId;
    }

    int assistOf() {
        return assistOf;
    }

    /** Whether I have a support spot to get open at. */
    boolean supporting() {
        return spotFrames > 0;
    }

    /** The support spot, in field coordinates (valid while {@link #supporting()}). */
    double spotX() {
        return spotX;
    }

    double spotY() {
        return spotY;
    }

    /** The active player strategy: pass or catch while those run, else the standing role. */
    int current() {
        if (passing()) {
            return Strategy.PASS;
        }
        if (catching()) {
            return Strategy.CATCH_PASS;
        }
        return role;
    }
}
