package org.smas.match.targets;

import java.util.Locale;

/**
 * A figure the project must reach (docs/DESIGN.md §7): what is measured, the threshold, its unit and which side
 * of the threshold passes. Reports print the target and judge a measured figure against it, so a verdict is
 * always computed, never written by hand.
 *
 * @param what      what the figure is, in a report's words
 * @param threshold the limit
 * @param unit      printed right after the number ({@code " ms"}, {@code " %"}, {@code "×"})
 * @param direction which side of the threshold meets the target
 */
public record Target(String what, double threshold, String unit, Direction direction) {

    /** Which side of the threshold meets a target. */
    public enum Direction {
        AT_MOST("≤"), AT_LEAST("≥"), ABOVE(">");

        private final String symbol;

        Direction(String symbol) {
            this.symbol = symbol;
        }

        boolean holds(double figure, double threshold) {
            return switch (this) {
                case AT_MOST -> figure <= threshold;
                case AT_LEAST -> figure >= threshold;
                case ABOVE -> figure > threshold;
            };
        }
    }

    /** Whether the figure meets the target; a missing figure (NaN) never does. */
    public boolean met(double figure) {
        return !Double.isNaN(figure) && direction.holds(figure, threshold);
    }

    /** "met", "missed", or "no figure" when nothing was measured (NaN). */
    public String verdict(double figure) {
        if (Double.isNaN(figure)) {
            return "no figure";
        }
        return met(figure) ? "met" : "missed";
    }

    /** The target as a report prints it, e.g. {@code ≤ 0.5 ms}. */
    public String text() {
        return direction.symbol + " " + number(threshold) + unit;
    }

    /** The target and its verdict in bold, e.g. {@code target ≤ 0.5 ms — **missed**}. */
    public String judged(double figure) {
        return "target " + text() + " — **" + verdict(figure) + "**";
    }

    private static String number(double v) {
        return v == Math.rint(v) ? Long.toString((long) v) : String.format(Locale.ROOT, "%s", v);
    }
}
