package org.smas.protocol;

/** Operation codes of robot actions. */
public final class ActionOp {
    /** Long form: move along the steer heading. */
    public static final int MOVE = 10;
    /** Long form: move and kick. */
    public static final int MOVE_AND_KICK = 11;

    /** Short form: stop where you are. */
    public static final int CODE_STOP = 0;
    /** Short form: kick without moving. */
    public static final int CODE_KICK = 1;
    /** Short form: keep the previous command for this tick. */
    public static final int CODE_KEEP = 2;

    private ActionOp() {
    }

    public static boolean isLongOp(int op) {
        return op == MOVE || op == MOVE_AND_KICK;
    }

    public static boolean isShortCode(int code) {
        return code >= CODE_STOP && code <= CODE_KEEP;
    }
}
