package EDU.gatech.cc.is.communication;

import java.io.Serializable;

/** A message between teammates. The simulator does not set {@link #sender} (as in TeamBots 2.0e). */
public class Message implements Cloneable, Serializable {
    private static final long serialVersionUID = 1L;

    public static final int BROADCAST = 0;
    public static final int MULTICAST = 1;
    public static final int UNICAST = 2;

    public int type = BROADCAST;
    public int sender;
    public int[] receivers = new int[0];

    /** A shallow copy, as handed to each receiver. */
    @Override
    public Object clone() {
        try {
            return super.clone();
        } catch (CloneNotSupportedException e) {
            throw new AssertionError(e);
        }
    }
}
