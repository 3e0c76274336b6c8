package org.smas.coach.passes;

import java.util.LinkedHashMap;
import java.util.Map;
import java.util.concurrent.atomic.AtomicLongArray;

/**
 * How many planned passes ended for each {@link PassEnd}. Counted on the decision thread, read from any (the report,
 * the panel).
 */
public final class PassEndCounts {
    private final AtomicLongArray counts = new AtomicLongArray(PassEnd.values().length);

    public void increment(PassEnd why) {
        counts.incrementAndGet(why.ordinal());
    }

    /** Passes ended, whatever the reason. */
    public long total() {
        long sum = 0;
        for (int i = 0; i < counts.length(); i++) {
            sum += counts.get(i);
        }
        return sum;
    }

    /** Every reason, in {@link PassEnd}'s order, keyed by {@link PassEnd#key()}. */
    public Map<String, Long> snapshot() {
        Map<String, Long> out = new LinkedHashMap<>();
        for (PassEnd e : PassEnd.values()) {
            out.put(e.key(), counts.get(e.ordinal()));
        }
        return out;
    }
}
