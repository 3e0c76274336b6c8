package EDU.gatech.cc.is.clay;

/** The average of two vectors, (a + b)/2 through the polar form; changes a's vector in place. */
public class v_Average_vv extends CachedVec2 {
    public static final boolean DEBUG = Node.DEBUG;
    private final NodeVec2 a;
    private final NodeVec2 b;

    public v_Average_vv(NodeVec2 a, NodeVec2 b) {
        this.a = a;
        this.b = b;
    }

    @Override
    void recompute(long timestamp) {
        last = a.Value(timestamp);
        last.add(b.Value(timestamp));
        last.setr(last.r * 0.5);
    }
}
