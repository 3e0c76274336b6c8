package org.smas.match.inproc;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.smas.match.launch.MatchConfig;
import org.smas.match.launch.MatchResult;
import org.smas.match.launch.SideSetup;
import org.smas.protocol.CoordinationMode;

/** Every kind of team plays either side; the coached team east has its coach and robots on the east. */
class EitherSideTest {
    private static final double MINUTES = 0.2;

    @TempDir
    Path tmp;

    private MatchResult play(String west, String east, long seed, String name) throws Exception {
        MatchConfig c = MatchConfig.lockstep(seed, MINUTES, tmp.resolve(name))
                .with(b -> b.west(SideSetup.parse(west, CoordinationMode.SYNCHRONIZED))
                .east(SideSetup.parse(east, CoordinationMode.SYNCHRONIZED))).withRecord(tmp.resolve(name + ".log"));
        return InProcessMatch.play(c);
    }

    @ParameterizedTest
    @CsvSource({"coached,dmod", "dmod,coached", "coached,baseline", "baseline,coached", "baseline,dmod",
        "dmod,baseline", "dmod,dmod"})
    void aShortMatchIsPlayedToItsEnd(String west, String east) throws Exception {
        JsonNode s = play(west, east, 11, "m").summary();
        assertThat(s.path("ticks").asLong()).isEqualTo(Math.round(MINUTES * 60 * 40));
        boolean coached = west.equals("coached") || east.equals("coached");
        assertThat(s.path("coach").isObject()).as("a coach played").isEqualTo(coached);
        assertThat(Files.readAllLines(tmp.resolve("m.log")).subList(0, 8)).contains("# west=" + (west.equals("coached") ? "remote" : west),
                "# east=" + (east.equals("coached") ? "remote" : east));
    }

    @Test
    void theCoachedTeamEastCommandsTheEastRobots() throws Exception {
        JsonNode s = play("dmod", "coached", 5, "east").summary();
        // the five east robots' actions, one each tick from each
        assertThat(s.path("actions_applied").asLong()).isEqualTo(5L * Math.round(MINUTES * 60 * 40));
        assertThat(s.path("actions_dropped_by_reason").path("not_remote").asLong()).isZero();
        assertThat(s.path("coach").path("frames").asLong()).isPositive();
        assertThat(s.path("mode").asText()).isEqualTo("synchronized");
        assertThat(Files.readAllBytes(tmp.resolve("east.log")))
                .as("the same match twice").isEqualTo(replay("dmod", "coached", 5));
    }

    private byte[] replay(String west, String east, long seed) throws Exception {
        play(west, east, seed, "again");
        return Files.readAllBytes(tmp.resolve("again.log"));
    }
}
