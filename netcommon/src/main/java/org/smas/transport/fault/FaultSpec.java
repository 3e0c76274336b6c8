package org.smas.transport.fault;

import java.time.Duration;
import java.util.Locale;

/**
 * The faults a LAN link brings, as injected by {@link FaultInjector}: parsed from
 * {@code loss=0.2,delay=5ms,jitter=3ms,dup=0.01,reorder=0.01} (any subset, any order; {@code none} or an
 * empty text for no faults).
 *
 * @param loss    probability that a message is lost (for TCP instructions: dropped before it is written)
 * @param delay   extra one-way delay of every message
 * @param jitter  the delay varies uniformly within ±jitter (never below zero)
 * @param dup     probability that a message arrives twice
 * @param reorder probability that a message is held back by one more delay-plus-jitter (at least 1 ms), so
 *                that the messages after it overtake it; all other messages keep their order
 */
public record FaultSpec(double loss, Duration delay, Duration jitter, double dup, double reorder) {

    /** No faults at all. */
    public static final FaultSpec NONE = new FaultSpec(0, Duration.ZERO, Duration.ZERO, 0, 0);

    /** The streams a match injects faults into, each with its own {@link #streamSeed}: frames to subscribers, */
    public static final String VISION_STREAM = "vision";
    /** robot actions into the simulator, */
    public static final String ACTIONS_STREAM = "actions";
    /** and coach instructions to the robots. */
    public static final String INSTRUCTIONS_STREAM = "instructions";

    private static final String KEYS = "loss, delay, jitter, dup, reorder";

    public FaultSpec {
        probability("loss", loss);
        probability("dup", dup);
        probability("reorder", reorder);
        if (delay == null || delay.isNegative() || jitter == null || jitter.isNegative()) {
            throw new IllegalArgumentException("faults: delay and jitter must be 0 or more");
        }
        if (delay.compareTo(Duration.ofSeconds(10)) > 0 || jitter.compareTo(Duration.ofSeconds(10)) > 0) {
            throw new IllegalArgumentException("faults: delay and jitter must be at most 10 s");
        }
    }

    private static void probability(String key, double p) {
        if (!(p >= 0 && p <= 1)) {
            throw new IllegalArgumentException("faults: " + key + " must be a probability 0..1, got " + p);
        }
    }

    /**
     * Parses a fault list such as {@code loss=0.2,delay=5ms,jitter=3ms,dup=0.01,reorder=0.01}. Times take a
     * unit ({@code us}, {@code ms}, {@code s}; a bare {@code 0} is fine), probabilities are 0..1 or a
     * percentage ({@code 20%}).
     *
     * @throws IllegalArgumentException with a message naming the bad item
     */
    public static FaultSpec parse(String text) {
        if (text == null || text.isBlank() || text.trim().equalsIgnoreCase("none")) {
            return NONE;
        }
        double loss = 0;
        double dup = 0;
        double reorder = 0;
        Duration delay = Duration.ZERO;
        Duration jitter = Duration.ZERO;
        for (String item : text.split(",")) {
            String it = item.trim();
            if (it.isEmpty()) {
                continue;
            }
            int eq = it.indexOf('=');
            if (eq <= 0 || eq == it.length() - 1) {
                throw new IllegalArgumentException("faults: '" + it + "' is not KEY=VALUE (keys: " + KEYS + ")");
            }
            String key = it.substring(0, eq).trim().toLowerCase(Locale.ROOT);
            String value = it.substring(eq + 1).trim();
            switch (key) {
                case "loss" -> loss = parseProbability(key, value);
                case "dup", "duplicate" -> dup = parseProbability(key, value);
                case "reorder" -> reorder = parseProbability(key, value);
                case "delay" -> delay = parseDuration(key, value);
                case "jitter" -> jitter = parseDuration(key, value);
                default -> throw new IllegalArgumentException("faults: unknown key '" + key + "' (keys: " + KEYS + ")");
            }
        }
        return new FaultSpec(loss, delay, jitter, dup, reorder);
    }

    private static double parseProbability(String key, String value) {
        try {
            double p = value.endsWith("%")
                    ? Double.parseDouble(value.substring(0, value.length() - 1).trim()) / 100
                    : Double.parseDouble(value);
            probability(key, p);
            return p;
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException("faults: " + key + "=" + value + " is not a probability (0..1 or N%)");
        }
    }

    private static Duration parseDuration(String key, String value) {
        String v = value.toLowerCase(Locale.ROOT);
        long nanosPerUnit;
        String number;
        if (v.endsWith("us")) {
            nanosPerUnit = 1_000;
            number = v.substring(0, v.length() - 2);
        } else if (v.endsWith("ms")) {
            nanosPerUnit = 1_000_000;
            number = v.substring(0, v.length() - 2);
        } else if (v.endsWith("s")) {
            nanosPerUnit = 1_000_000_000;
            number = v.substring(0, v.length() - 1);
        } else if (v.equals("0")) {
            return Duration.ZERO;
        } else {
            throw new IllegalArgumentException("faults: " + key + "=" + value + " needs a unit (us, ms or s), e.g. 5ms");
        }
        try {
            double n = Double.parseDouble(number.trim());
            if (!(n >= 0) || Double.isInfinite(n)) {
                throw new IllegalArgumentException("faults: " + key + " must be 0 or more, got " + value);
            }
            return Duration.ofNanos(Math.round(n * nanosPerUnit));
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException("faults: " + key + "=" + value + " is not a time such as 5ms");
        }
    }

    /** True when nothing is injected. */
    public boolean isNone() {
        return loss == 0 && dup == 0 && reorder == 0 && delay.isZero() && jitter.isZero();
    }

    /** The spec in the form {@link #parse} reads. */
    @Override
    public String toString() {
        if (isNone()) {
            return "none";
        }
        return String.format(Locale.ROOT, "loss=%s,delay=%sus,jitter=%sus,dup=%s,reorder=%s", num(loss),
                delay.toNanos() / 1000, jitter.toNanos() / 1000, num(dup), num(reorder));
    }

    private static String num(double d) {
        return d == Math.rint(d) ? Long.toString((long) d) : Double.toString(d);
    }

    /** A seed for one fault stream (vision out, actions in, …) derived from a run's seed, so streams differ. */
    public static long streamSeed(long seed, String stream) {
        long h = seed * 0x9E3779B97F4A7C15L + stream.hashCode();
        h ^= h >>> 33;
        h *= 0xff51afd7ed558ccdL;
        h ^= h >>> 33;
        return h;
    }
}
