package EDU.gatech.cc.is.clay;

import EDU.gatech.cc.is.util.Vec2;

/**
 * Every vector of an array minus one vector, in place on the input array; each call answers a fresh array of
 * fresh copies. Its stamp starts at −1, so at timestamp 0 it recomputes on every call.
 */
public class va_Subtract_vav extends NodeVec2Array {
    public static final boolean DEBUG = Node.DEBUG;
    private final StampCache cache = new StampCache(-1);
    private final NodeVec2Array vectors;
    private final NodeVec2 minus;
    private Vec2[] last = new Vec2[0];

    public va_Subtract_vav(NodeVec2Array vectors, NodeVec2 minus) {
        this.vectors = vectors;
        this.minus = minus;
    }

    @Override
    public Vec2[] Value(long timestamp) {
        if (cache.stale(timestamp)) {
            last = vectors.Value(timestamp);
            Vec2 w = minus.Value(timestamp);
            for (Vec2 v : last) {
                v.sub(w);
            }
        }
        Vec2[] out = new Vec2[last.length];
        for (int i = 0; i < out.length; i++) {
            out[i] = new Vec2(last[i].x, last[i].y);
        }
        return out;
    }
}
