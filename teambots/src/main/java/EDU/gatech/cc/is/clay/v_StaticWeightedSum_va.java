package EDU.gatech.cc.is.clay;

import EDU.gatech.cc.is.util.Vec2;

/**
 * The weighted sum of the vectors in {@link #embedded} up to the first empty slot; no normalisation. The
 * arrays are read at every recomputation, so they may be filled after construction.
 */
public class v_StaticWeightedSum_va extends CachedVec2 {
    public static final boolean DEBUG = Node.DEBUG;
    public static final int MAX_COMPONENTS = 20;

    public NodeVec2[] embedded = new NodeVec2[MAX_COMPONENTS];
    public double[] weights = new double[MAX_COMPONENTS];

    public v_StaticWeightedSum_va() {
    }

    @Override
    void recompute(long timestamp) {
        last.setr(0);
        for (int i = 0; embedded[i] != null; i++) {
            Vec2 v = embedded[i].Value(timestamp);
            v.setr(v.r * weights[i]);
            last.add(v);
        }
    }
}
