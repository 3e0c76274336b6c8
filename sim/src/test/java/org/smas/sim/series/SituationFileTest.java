package org.smas.sim.series;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Set;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.smas.sim.SimMain;
import picocli.CommandLine;

class SituationFileTest {
    @TempDir
    Path dir;

    private static final String GOOD = "{\"ball\": [0, 0], \"kick_within_s\": 1}";

    @Test
    void whatIsWrittenReadsBackTheSame() throws Exception {
        Situation s = new Situation(7, 42, 0.1, -0.2,
                List.of(new Situation.Placement(8, -0.05, -0.2, 0.3), new Situation.Placement(15, 1.2, 0, Math.PI)),
                Set.of(6, 14), 6);
        Path f = dir.resolve("s.json");
        Files.writeString(f, SituationFile.write(List.of(s, s)));
        assertThat(SituationFile.read(f, 1)).containsExactly(s, s);
    }

    @Test
    void numberAndSeedDefaultToThePositionAndTheSimulatorsSeed() throws Exception {
        Path f = dir.resolve("s.json");
        Files.writeString(f, "{\"situations\": [" + GOOD + ", " + GOOD + "]}");
        List<Situation> read = SituationFile.read(f, 9);
        assertThat(read).extracting(Situation::number).containsExactly(1, 2);
        assertThat(read).extracting(Situation::seed).containsExactly(9L, 9L);
    }

    @ParameterizedTest
    @CsvSource(delimiter = '|', value = {
        "{}                                                          | non-empty \"situations\" array",
        "{\"situations\": []}                                         | non-empty \"situations\" array",
        "{\"situations\": [{\"kick_within_s\": 1}]}                   | situation 1: \"ball\" must be [x, y]",
        "{\"situations\": [{\"ball\": [3, 0], \"kick_within_s\": 1}]} | the ball at (3.0, 0.0) is off the field",
        "{\"situations\": [{\"ball\": [0, 0]}]}                       | kick_within_s must be a number",
        "{\"situations\": [{\"ball\": [0, 0], \"kick_within_s\": 0}]} | kick_within_s must be positive",
        "{\"situations\": [{\"ball\": [0, 0], \"kick_within_s\": 1, \"frozen\": [5]}]} | robot ids are 6..15",
        "{\"situations\": [{\"ball\": [0, 0], \"kick_within_s\": 1, \"robots\": [{\"id\": 8, \"x\": 0, \"y\": 0, "
                + "\"heading\": 0}, {\"id\": 8, \"x\": 0, \"y\": 0, \"heading\": 0}]}]} | robot 8 is placed twice",
        "not json                                                    | cannot read",
    })
    void badFilesAreRefusedSayingWhere(String text, String message) throws Exception {
        Path f = dir.resolve("bad.json");
        Files.writeString(f, text);
        assertThatThrownBy(() -> SituationFile.read(f, 1)).isInstanceOf(IllegalArgumentException.class)
                .hasMessageStartingWith("--scenarios " + f).hasMessageContaining(message);
    }

    @Test
    void theSimulatorRefusesABadFileOrARecordingBeforeItOpensAPort() throws Exception {
        Path bad = dir.resolve("bad.json");
        Files.writeString(bad, "{\"situations\": []}");
        Path good = dir.resolve("good.json");
        Files.writeString(good, "{\"situations\": [" + GOOD + "]}");
        assertThat(run("--headless", "--scenarios", bad.toString())).isEqualTo(2);
        assertThat(run("--headless", "--scenarios", dir.resolve("missing.json").toString())).isEqualTo(2);
        assertThat(run("--headless", "--scenarios", good.toString(), "--record", dir.resolve("x.log").toString()))
                .isEqualTo(2);
    }

    private static int run(String... args) {
        PrintStream old = System.err;
        try {
            System.setErr(new PrintStream(new ByteArrayOutputStream(), true, StandardCharsets.UTF_8));
            return new CommandLine(new SimMain()).execute(args);
        } finally {
            System.setErr(old);
        }
    }
}
