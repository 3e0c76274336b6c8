package org.smas.match.launch;

import java.util.ArrayList;
import java.util.List;
import java.util.function.Predicate;

/**
 * JVM options every process of a local match gets before the user's ({@code --java-opts}, {@code --rcs-java-opts}).
 * The seven JVMs share one machine, where in a match of minutes the C2 compiler's work is most of their CPU time and
 * competes with the match itself: C1 alone and the serial collector (no collector threads) cut the seven processes'
 * CPU time by about half and raise the lockstep speed accordingly (docs/ARCHITECTURE.md, "Threads"). A young
 * generation of 4 MB: with the JVM's own (about an eighth of the machine's memory) a process never collects in a
 * match and every 4 KB it allocates is a page the kernel must fault in and zero, each time, which cost a quarter of
 * the lockstep speed; a small young generation is collected again and again in the same pages (docs/ARCHITECTURE.md,
 * "The young generation, and where the secret's cost went"). Compile thresholds a tenth of the JVM's: per-frame code
 * runs 40 times a second in real time, so at the JVM's thresholds (200 calls) it ran interpreted for the first 5 s of
 * a match, and its answers then were most of the 1-minute match's p90; at a tenth it is compiled within half a
 * second, and lockstep gains too (docs/ARCHITECTURE.md, "Real-time response"). A process on a machine of its own
 * (smas sim, coach, rcs) keeps the JVM's defaults. An option of the user's on the same subject replaces the default.
 */
public final class JvmDefaults {
    static final String C1_ONLY = "-XX:TieredStopAtLevel=1";
    static final String SERIAL_GC = "-XX:+UseSerialGC";
    static final String SMALL_YOUNG_GENERATION = "-Xmn4m";
    static final String EARLY_COMPILATION = "-XX:CompileThresholdScaling=0.1";
    /** The defaults as the commands' help lists them. */
    public static final String LISTED = C1_ONLY + " " + SERIAL_GC + " " + SMALL_YOUNG_GENERATION + " "
            + EARLY_COMPILATION;

    /** A default, and which of the user's options are on its subject (and so replace it). */
    private record Default(String option, Predicate<String> sameSubject) {
    }

    private static final List<Default> DEFAULTS = List.of(
            new Default(C1_ONLY, o -> o.contains("TieredStopAtLevel") || o.contains("TieredCompilation")),
            new Default(SERIAL_GC, o -> o.matches("-XX:[+-]Use\\w*GC")),
            new Default(SMALL_YOUNG_GENERATION, o -> o.startsWith("-Xmn") || o.contains("NewSize")
                    || o.contains("NewRatio")),
            new Default(EARLY_COMPILATION, o -> o.contains("CompileThreshold")));

    private JvmDefaults() {
    }

    /** The defaults that none of {@code userOpts} overrides, in the order above. */
    static List<String> notOverriddenBy(List<String> userOpts) {
        List<String> out = new ArrayList<>(DEFAULTS.size());
        for (Default d : DEFAULTS) {
            if (userOpts.stream().noneMatch(d.sameSubject())) {
                out.add(d.option());
            }
        }
        return out;
    }
}
