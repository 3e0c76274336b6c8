package org.smas.protocol;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

/** Every concrete message shown in docs/PROTOCOL.md decodes, so the reference cannot drift from the code. */
class ProtocolDocExamplesTest {

    static Path protocolDoc() {
        String root = System.getProperty("smas.root");
        if (root != null && Files.isRegularFile(Path.of(root, "docs/PROTOCOL.md"))) {
            return Path.of(root, "docs/PROTOCOL.md");
        }
        for (Path p = Path.of("").toAbsolutePath(); p != null; p = p.getParent()) {
            if (Files.isRegularFile(p.resolve("docs/PROTOCOL.md"))) {
                return p.resolve("docs/PROTOCOL.md");
            }
        }
        throw new IllegalStateException("docs/PROTOCOL.md not found; set -Dsmas.root");
    }

    /** Lines of fenced blocks holding a concrete message (a numeric TAG), without the trailing annotation. */
    static List<String> examples() throws Exception {
        List<String> out = new ArrayList<>();
        boolean inBlock = false;
        for (String line : Files.readAllLines(protocolDoc())) {
            if (line.startsWith("```")) {
                inBlock = !inBlock;
                continue;
            }
            int at = line.indexOf("CH ");
            if (!inBlock || at < 0 || line.contains("…")) {
                continue;
            }
            String text = line.substring(at);
            int note = text.indexOf("   ");
            if (note > 0) {
                text = text.substring(0, note);
            }
            if (text.matches("CH \\d;TAG \\d+;.*")) {
                out.add(text);
            }
        }
        return out;
    }

    @Test
    void everyExampleDecodes() throws Exception {
        ProtocolCodec codec = new ProtocolCodec();
        List<String> examples = examples();
        assertThat(examples).hasSizeGreaterThanOrEqualTo(20);
        for (String text : examples) {
            try {
                codec.decode(text);
            } catch (ProtocolException e) {
                throw new AssertionError("docs/PROTOCOL.md example does not decode: " + text + ": " + e.getMessage(), e);
            }
        }
        assertThat(codec.unknownPieces()).isZero();
    }
}
