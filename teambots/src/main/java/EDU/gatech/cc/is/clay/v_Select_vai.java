package EDU.gatech.cc.is.clay;

/** The vector of the slot an int node selects (its absolute value); only that child is evaluated. */
public class v_Select_vai extends CachedVec2 {
    public static final boolean DEBUG = Node.DEBUG;
    public static final int MAX_EMBEDDED = 20;

    public NodeVec2[] embedded = new NodeVec2[MAX_EMBEDDED];
    private final NodeInt selector;

    public v_Select_vai(NodeInt selector) {
        this.selector = selector;
    }

    @Override
    void recompute(long timestamp) {
        int k = Math.abs(selector.Value(timestamp));
        if (k >= MAX_EMBEDDED) {
            System.out.println("v_Select_vai: selector " + k + " out of range");
        } else if (embedded[k] == null) {
            System.out.println("v_Select_vai: slot " + k + " is empty");
        } else {
            last = embedded[k].Value(timestamp);
        }
    }
}
