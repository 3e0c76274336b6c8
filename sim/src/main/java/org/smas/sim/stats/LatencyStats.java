package org.smas.sim.stats;

import java.util.ArrayList;
import java.util.List;

import org.HdrHistogram.Histogram;
import org.smas.report.Latency;

/**
 * The message cycle as the simulator sees it, per action: response time (frame sent → action received), the
 * RCS's own decision time (from the action's {@code DT}) and the network part (response − decision), in
 * microseconds, reported in milliseconds. Thread-safe.
 */
public final class LatencyStats {
    private static final long MAX_MICROS = 3_600_000_000L;

    private final Histogram response = new Histogram(MAX_MICROS, 3);
    private final Histogram decision = new Histogram(MAX_MICROS, 3);
    private final Histogram network = new Histogram(MAX_MICROS, 3);

    /** Records one action; {@code decisionMicros} −1 when the RCS did not say. */
    public synchronized void record(long responseMicros, long decisionMicros) {
        long r = clamp(responseMicros);
        response.recordValue(r);
        if (decisionMicros >= 0) {
            long d = clamp(decisionMicros);
            decision.recordValue(d);
            network.recordValue(Math.max(0, r - d));
        }
    }

    private static long clamp(long v) {
        return Math.max(0, Math.min(MAX_MICROS, v));
    }

    public synchronized Latency responseMs() {
        return summary(response);
    }

    public synchronized Latency decisionMs() {
        return summary(decision);
    }

    public synchronized Latency networkMs() {
        return summary(network);
    }

    public synchronized long count() {
        return response.getTotalCount();
    }

    private static Latency summary(Histogram h) {
        long n = h.getTotalCount();
        // the whole distribution, HdrHistogram style: the value at each percentile, for a log-axis plot
        List<List<Double>> dist = new ArrayList<>();
        if (n > 0) {
            for (double p : DISTRIBUTION) {
                dist.add(List.of(p, h.getValueAtPercentile(p) / 1000.0));
            }
        }
        return new Latency(n == 0 ? 0.0 : h.getValueAtPercentile(50) / 1000.0,
                n == 0 ? 0.0 : h.getValueAtPercentile(90) / 1000.0, n == 0 ? 0.0 : h.getValueAtPercentile(99) / 1000.0,
                n == 0 ? 0.0 : h.getMaxValue() / 1000.0, n == 0 ? 0.0 : h.getMean() / 1000.0, n, dist);
    }

    /** Percentiles of the reported distribution: each step halves what is left above it. */
    static final double[] DISTRIBUTION = {0, 50, 75, 87.5, 93.75, 96.875, 98.4375, 99.21875, 99.609375, 99.8046875,
        99.90234375, 99.951171875, 99.9755859375, 99.98779296875, 100};
}
