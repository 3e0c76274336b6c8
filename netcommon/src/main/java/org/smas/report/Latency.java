package org.smas.report;

import java.util.List;

/**
 * One latency's figures in ms; {@code distribution} holds {@code [percentile, value]} pairs, each step
 * halving what is left above it (empty without data).
 */
public record Latency(double p50, double p90, double p99, double max, double mean, long count,
                      List<List<Double>> distribution) {
    public Latency {
        distribution = distribution == null ? List.of() : List.copyOf(distribution);
    }
}
