package org.smas.teambots.load;

import java.io.PrintStream;
import java.util.SplittableRandom;

/**
 * What a team's rewritten calls reach instead of JVM-wide state: its console and its random numbers. Every
 * side's class loader defines its own copy of this class, so the two sides never share it; the host sets the
 * fields after loading. Uses only JDK classes, as a team's loader sees no other.
 */
public final class TeamRuntime {
    /** The team's {@code System.out}. */
    public static PrintStream out = System.out;
    /** The team's {@code System.err}. */
    public static PrintStream err = System.err;
    private static SplittableRandom random = new SplittableRandom(0);

    private TeamRuntime() {
    }

    /** Restarts the team's random stream. */
    public static void seed(long seed) {
        random = new SplittableRandom(seed);
    }

    /** Instead of {@code Math.random()}: uniform in [0, 1) from the match's stream. */
    public static double random() {
        return random.nextDouble();
    }

    /** Instead of the clock-based seed of {@code new Random()}. */
    public static long nextSeed() {
        return random.nextLong();
    }

    /** Instead of {@code Throwable.printStackTrace()}, which prints to the JVM's stderr. */
    public static void printStackTrace(Throwable t) {
        t.printStackTrace(err);
    }
}
