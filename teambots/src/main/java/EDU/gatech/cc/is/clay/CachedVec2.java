package EDU.gatech.cc.is.clay;

import EDU.gatech.cc.is.util.Vec2;

/**
 * A vector node with the style-A cache: recomputes {@link #last} at most once per timestamp (never at 0) and
 * answers a fresh {@code new Vec2(x, y)} of it, starting from (1, 0).
 */
abstract class CachedVec2 extends NodeVec2 {
    private final StampCache cache = new StampCache(0);
    /** The cached vector; recomputations may replace it by an input's own object. */
    Vec2 last = new Vec2();

    @Override
    public Vec2 Value(long timestamp) {
        if (cache.stale(timestamp)) {
            recompute(timestamp);
        }
        return new Vec2(last.x, last.y);
    }

    abstract void recompute(long timestamp);
}
