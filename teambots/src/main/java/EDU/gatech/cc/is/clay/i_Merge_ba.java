package EDU.gatech.cc.is.clay;

/**
 * The booleans of {@link #embedded} as the bits of an int, slot 0 the most significant, up to the first empty
 * slot after slot 0. Recomputes whenever the timestamp differs from the last one (stamp starts at −1).
 */
public class i_Merge_ba extends NodeInt {
    public static final int MAX_EMBEDDED = 20;

    public NodeBoolean[] embedded = new NodeBoolean[MAX_EMBEDDED];
    private long stamp = -1;
    private int last;

    public i_Merge_ba() {
    }

    @Override
    public int Value(long timestamp) {
        if (timestamp != stamp) {
            stamp = timestamp;
            int v = embedded[0] == null ? 0 : embedded[0].intValue(timestamp);
            for (int i = 1; embedded[i] != null; i++) {
                v = 2 * v + embedded[i].intValue(timestamp);
            }
            last = v;
        }
        return last;
    }
}
