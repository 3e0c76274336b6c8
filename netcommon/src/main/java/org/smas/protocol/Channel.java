package org.smas.protocol;

/** Source channel codes of the {@code CH} piece. */
public final class Channel {
    /** The vision system (simulator side). */
    public static final int VISION = 1;
    /** The coaching system. */
    public static final int COACH = 2;
    /** A robot control system. */
    public static final int RCS = 7;

    private Channel() {
    }

    public static boolean isKnown(int ch) {
        return ch == VISION || ch == COACH || ch == RCS;
    }
}
