package org.smas.match;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Set;
import java.util.stream.Collectors;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;
import org.smas.match.launch.MatchConfig;
import picocli.CommandLine;

/** A coach option the coach would refuse fails before any process starts, on both engines. */
class EngineCheckTest {
    @TempDir
    Path tmp;

    @ParameterizedTest
    @EnumSource(MatchEngineKind.class)
    void badCoachOptionsAreRefusedUpFront(MatchEngineKind engine) {
        MatchConfig c = MatchConfig.lockstep(1, 0.1, tmp.resolve("x")).with(b -> b.coachArgs(List.of("--supporters", "5")));
        assertThatThrownBy(() -> engine.check(c)).isInstanceOf(IllegalArgumentException.class)
                .hasMessageContaining("supporters must be 0..3");
        assertThat(new CommandLine(new MatchMain()).execute("--engine", engine.label(), "--clock", "lockstep",
                "--minutes", "0.1", "--pass-policy", "bogus")).isEqualTo(2);
    }

    /** Without --keep-logs, smas match leaves no temporary log directory behind, whether it plays or refuses. */
    @Test
    void inProcessMatchesLeaveNoTemporaryLogDirectory() throws IOException {
        Set<Path> before = matchTempDirs();
        assertThat(new CommandLine(new MatchMain()).execute("--engine", "inproc", "--clock", "lockstep",
                "--minutes", "0.02", "--seed", "3")).isEqualTo(0);
        assertThat(new CommandLine(new MatchMain()).execute("--engine", "inproc", "--clock", "lockstep",
                "--minutes", "0.02", "--pass-policy", "bogus")).isEqualTo(2);
        assertThat(matchTempDirs()).isSubsetOf(before);
    }

    private static Set<Path> matchTempDirs() throws IOException {
        try (Stream<Path> s = Files.list(Path.of(System.getProperty("java.io.tmpdir")))) {
            return s.filter(p -> p.getFileName().toString().startsWith("smas-match-")).collect(Collectors.toSet());
        }
    }
}
