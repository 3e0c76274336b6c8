package org.smas.auth;

import com.sun.management.HotSpotDiagnosticMXBean;
import java.lang.management.ManagementFactory;

/**
 * Whether this JVM's C2 compiler runs ({@code -XX:TieredStopAtLevel} 4, the default). Only C2 hashes SHA-256 with
 * the CPU's instructions; the processes of a local match run C1 code alone (docs/ARCHITECTURE.md, "Threads"), where
 * the JDK's SHA-256 is plain Java and our own is the cheaper ({@link Hmac#keyed}). Read once, on the first key.
 */
final class CompilerCheck {
    static final boolean C2_COMPILES = c2Compiles();

    private CompilerCheck() {
    }

    private static boolean c2Compiles() {
        try {
            HotSpotDiagnosticMXBean vm = ManagementFactory.getPlatformMXBean(HotSpotDiagnosticMXBean.class);
            return vm == null || compilesWithC2(vm.getVMOption("TieredStopAtLevel").getValue());
        } catch (RuntimeException | LinkageError e) {
            return true; // not HotSpot: its own digest is the best guess
        }
    }

    /** Whether a JVM with this {@code -XX:TieredStopAtLevel} runs C2 (level 4; 1–3 are C1's). */
    static boolean compilesWithC2(String tieredStopAtLevel) {
        return Integer.parseInt(tieredStopAtLevel.trim()) >= 4;
    }
}
