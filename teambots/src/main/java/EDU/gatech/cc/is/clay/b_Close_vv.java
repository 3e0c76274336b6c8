package EDU.gatech.cc.is.clay;

import EDU.gatech.cc.is.util.Vec2;

/** Whether two points are closer than a range (strictly); subtracts b from a's vector in place. */
public class b_Close_vv extends NodeBoolean {
    public static final boolean DEBUG = Node.DEBUG;
    private final StampCache cache = new StampCache(0);
    private final double range;
    private final NodeVec2 a;
    private final NodeVec2 b;
    private boolean last;

    public b_Close_vv(double range, NodeVec2 a, NodeVec2 b) {
        this.range = range;
        this.a = a;
        this.b = b;
    }

    @Override
    public boolean Value(long timestamp) {
        if (cache.stale(timestamp)) {
            Vec2 p = a.Value(timestamp);
            p.sub(b.Value(timestamp));
            last = Math.abs(p.r) < range;
        }
        return last;
    }
}
