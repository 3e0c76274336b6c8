package org.smas.tests.system;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.TestInfo;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.extension.ExtendWith;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.smas.match.MatchEngineKind;
import org.smas.match.launch.MatchConfig;
import org.smas.match.launch.MatchResult;
import org.smas.match.regression.JsonDiff;
import org.smas.match.regression.MatchLogDigest;
import org.smas.match.regression.RegressionRecord;
import org.smas.match.summary.JsonFiles;

import java.io.InputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.CompletableFuture;
import java.util.concurrent.TimeUnit;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * Short seeded lockstep matches with all seven processes real, and the same matches on the in-process
 * engine, must reproduce their stored summaries ({@code src/test/resources/regression/seed-N.json}) exactly:
 * score, goals, ticks, pass counts and the SHA-256 of the match log. Re-record after an intended behaviour change (tests/README.md):
 * {@code mvn -B -pl tests verify -Dsmas.rerecord=true}.
 */
@Tag("system")
@Timeout(value = 3, unit = TimeUnit.MINUTES)
@ExtendWith(KeepLogsOnFailure.class)
class RegressionMatchesTest {
    static final double MINUTES = 0.5;
    private static final boolean RERECORD = Boolean.getBoolean("smas.rerecord");

    /**
     * Seeds 1–3 with the coach's defaults (seed 1 holds a completed pass, seeds 2 and 3 a goal each); seeds 13 and
     * 144 with the design's pass rule, so the records hold more of the coach's pass orders (seed 13: seven, one
     * kicked, reaching another teammate than the receiver; seed 144: five, none kicked).
     */
    @ParameterizedTest(name = "seed {0} {1}")
    @CsvSource({"1,", "2,", "3,", "13,design", "144,design"})
    void matchReproducesItsStoredSummaryAndReplays(long seed, String passPolicy, TestInfo info) throws Exception {
        Path dir = SystemLogs.fresh(info);
        List<String> coach = passPolicy == null ? List.of() : List.of("--pass-policy", passPolicy);
        ObjectNode actual = playRecorded(MatchConfig.lockstep(seed, MINUTES, dir).with(b -> b.coachArgs(coach)), dir);

        Path stored = storedFile(passPolicy == null ? "seed-" + seed : "seed-" + seed + "-" + passPolicy);
        if (RERECORD) {
            JsonFiles.write(stored, actual);
        } else {
            JsonNode expected = expected(stored.getFileName().toString());
            List<String> changes = JsonDiff.diff(expected, actual);
            assertThat(changes).as("seed %d differs from %s (expected → actual):%n  %s%n"
                            + "If the change is intended, re-record: mvn -B -pl tests verify -Dsmas.rerecord=true",
                    seed, stored, String.join("\n  ", changes)).isEmpty();
        }

        // the in-process engine plays the very same match
        Path inprocLog = dir.resolve("inproc.log");
        MatchResult inproc = MatchEngineKind.INPROC.runner().play(MatchConfig.lockstep(seed, MINUTES,
                dir.resolve("inproc")).with(b -> b.coachArgs(coach)).withRecord(inprocLog));
        assertThat(JsonDiff.diff(actual, RegressionRecord.of(inproc.summary(), MatchLogDigest.sha256(inprocLog))))
                .as("the inproc engine's record of seed %d (processes → inproc)", seed).isEmpty();

        Path replayOut = dir.resolve("replay.log");
        int code = SystemMatches.replay(dir.resolve("match.log"), replayOut);
        assertThat(code).as("replay of the match log verifies (output in %s):%n%s", replayOut,
                Files.readString(replayOut)).isZero();
        SystemMatches.assertCleanLogs(List.of(replayOut));
    }

    /** Two runs of one seed at the same time, competing for the two cores, still play the same match. */
    @Test
    void sameSeedSideBySidePlaysTheSameMatch(TestInfo info) throws Exception {
        Path dir = SystemLogs.fresh(info);
        CompletableFuture<ObjectNode> a = CompletableFuture.supplyAsync(() -> playUnchecked(4, dir.resolve("a")));
        CompletableFuture<ObjectNode> b = CompletableFuture.supplyAsync(() -> playUnchecked(4, dir.resolve("b")));

        ObjectNode first = a.get(150, TimeUnit.SECONDS);
        ObjectNode second = b.get(150, TimeUnit.SECONDS);

        assertThat(JsonDiff.diff(first, second)).as("the same seed gave different matches").isEmpty();
    }

    private static ObjectNode playUnchecked(long seed, Path dir) {
        try {
            Files.createDirectories(dir);
            return playRecorded(MatchConfig.lockstep(seed, MINUTES, dir), dir);
        } catch (Exception e) {
            throw new IllegalStateException(e);
        }
    }

    private static ObjectNode playRecorded(MatchConfig config, Path dir) throws Exception {
        Path log = dir.resolve("match.log");
        MatchResult r = SystemMatches.play(config.withRecord(log));
        SystemMatches.assertCleanLogs(r);
        return RegressionRecord.of(r.summary(), MatchLogDigest.sha256(log));
    }

    /** The stored summary in the source tree (where a re-record writes). */
    static Path storedFile(String name) {
        String dir = System.getProperty("smas.regression.dir");
        Path base = dir != null && !dir.isBlank() ? Path.of(dir)
                : SystemMatches.INSTALL.root().resolve("tests/src/test/resources/regression");
        return base.resolve(name + ".json");
    }

    private static JsonNode expected(String file) throws Exception {
        try (InputStream in = RegressionMatchesTest.class.getResourceAsStream("/regression/" + file)) {
            assertThat(in).as("no stored summary %s; record it: mvn -B -pl tests verify -Dsmas.rerecord=true",
                    file).isNotNull();
            return JsonFiles.MAPPER.readTree(in);
        }
    }
}
