package org.smas.match.launch;

import java.util.ArrayList;
import java.util.List;

/**
 * JVM options every process of a local match gets before the user's ({@code --java-opts}, {@code --rcs-java-opts}).
 * The seven JVMs share one machine, where in a match of minutes the C2 compiler's work is most of their CPU time and
 * competes with the match itself: C1 alone and the serial collector (no collector threads) cut the seven processes'
 * CPU time by about half and raise the lockstep speed accordingly (docs/ARCHITECTURE.md, "Threads"). A process on a
 * machine of its own (smas sim, coach, rcs) keeps the JVM's defaults. An option of the user's on the same subject
 * replaces the default.
 */
final class JvmDefaults {
    static final String C1_ONLY = "-XX:TieredStopAtLevel=1";
    static final String SERIAL_GC = "-XX:+UseSerialGC";

    private JvmDefaults() {
    }

    /** The defaults that none of {@code userOpts} overrides. */
    static List<String> notOverriddenBy(List<String> userOpts) {
        List<String> out = new ArrayList<>(2);
        if (userOpts.stream().noneMatch(o -> o.contains("TieredStopAtLevel") || o.contains("TieredCompilation"))) {
            out.add(C1_ONLY);
        }
        if (userOpts.stream().noneMatch(o -> o.matches("-XX:[+-]Use\\w*GC"))) {
            out.add(SERIAL_GC);
        }
        return out;
    }
}
