package org.smas.match.launch;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/**
 * JVM options every process of a local match gets before the user's ({@code --java-opts}, {@code --rcs-java-opts}).
 * The seven JVMs share one machine, where in a match of minutes the C2 compiler's work is most of their CPU time and
 * competes with the match itself: C1 alone and the serial collector (no collector threads) cut the seven processes'
 * CPU time by about half and raise the lockstep speed accordingly (docs/ARCHITECTURE.md, "Threads"). C1 alone,
 * though, hashes without the CPU's SHA instructions (only C2 uses them) and makes every HMAC-SHA256 of the team
 * secret 4 to 10 times slower: so C2 compiles the SHA-256 digest and nothing else (a compiler directive), and
 * everything else stays C1 code. A process on a machine of its own (smas sim, coach, rcs) keeps the JVM's defaults.
 * An option of the user's on the same subject replaces the default.
 */
final class JvmDefaults {
    static final String SERIAL_GC = "-XX:+UseSerialGC";
    static final String DIAGNOSTIC = "-XX:+UnlockDiagnosticVMOptions";
    static final String DIRECTIVES = "-XX:CompilerDirectivesFile=";
    /** C2 for the SHA-256 digest (its intrinsics), no C2 for any other method: the first matching directive applies. */
    static final String C2_FOR_DIGESTS_ONLY = """
            [ { match: ["sun/security/provider/SHA2.*", "sun/security/provider/SHA2$SHA256.*",
                        "sun/security/provider/DigestBase.*"], c2: { Exclude: false } },
              { match: "*.*", c2: { Exclude: true } } ]
            """;

    private JvmDefaults() {
    }

    /** The defaults that none of {@code userOpts} overrides. */
    static List<String> notOverriddenBy(List<String> userOpts) {
        List<String> out = new ArrayList<>(3);
        if (userOpts.stream().noneMatch(o -> o.contains("TieredStopAtLevel") || o.contains("TieredCompilation")
                || o.contains("CompilerDirectives"))) {
            out.add(DIAGNOSTIC);
            out.add(DIRECTIVES + DirectivesFile.PATH);
        }
        if (userOpts.stream().noneMatch(o -> o.matches("-XX:[+-]Use\\w*GC"))) {
            out.add(SERIAL_GC);
        }
        return out;
    }

    /** The directives, written once per launcher to a file of its own (a JVM reads them from a file only). */
    private static final class DirectivesFile {
        static final Path PATH = write();

        private static Path write() {
            try {
                Path p = Files.createTempFile("smas-jit-", ".json");
                p.toFile().deleteOnExit();
                Files.writeString(p, C2_FOR_DIGESTS_ONLY, StandardCharsets.US_ASCII);
                return p;
            } catch (IOException e) {
                throw new UncheckedIOException("cannot write the JIT directives file", e);
            }
        }
    }
}
