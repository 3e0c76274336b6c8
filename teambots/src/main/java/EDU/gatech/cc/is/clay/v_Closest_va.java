package EDU.gatech.cc.is.clay;

import EDU.gatech.cc.is.util.Vec2;

/** The shortest vector of an array (the first of equals); an empty array gives the zero vector. */
public class v_Closest_va extends CachedVec2 {
    public static final boolean DEBUG = Node.DEBUG;
    private final NodeVec2Array vectors;

    public v_Closest_va(NodeVec2Array vectors) {
        this.vectors = vectors;
    }

    @Override
    void recompute(long timestamp) {
        last.setr(0);
        double best = 99999999;
        for (Vec2 e : vectors.Value(timestamp)) {
            if (e.r < best) {
                best = e.r;
                last = e;
            }
        }
    }
}
