package EDU.gatech.cc.is.clay;

/**
 * The usual Clay cache rule (and, with a stamp starting at −1, that of {@code va_Subtract_vav}): recompute when the
 * timestamp is later than the stored one or is −1; only a positive timestamp moves the stamp.
 */
final class StampCache {
    private long stamp;

    StampCache(long initialStamp) {
        this.stamp = initialStamp;
    }

    /** Whether to recompute at {@code ts}; moves the stamp when so. */
    boolean stale(long ts) {
        if (ts > stamp || ts == -1) {
            if (ts > 0) {
                stamp = ts;
            }
            return true;
        }
        return false;
    }
}
