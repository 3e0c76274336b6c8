package org.smas.tests.system;

import org.smas.protocol.CoordinationMode;
import org.junit.jupiter.api.Tag;
import org.junit.jupiter.api.TestInfo;
import org.junit.jupiter.api.Timeout;
import org.junit.jupiter.api.extension.ExtendWith;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.smas.match.MatchEngineKind;
import org.smas.match.launch.MatchConfig;
import org.smas.match.launch.MatchResult;
import org.smas.auth.SecretSource;
import org.smas.match.launch.SideSetup;

import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermission;
import java.util.concurrent.TimeUnit;

import static org.assertj.core.api.Assertions.assertThat;

/**
 * One match engine, two deployments: the same seed and options played by the seven real processes over
 * loopback and by the in-process engine write the same match log, byte for byte, in both coordination modes —
 * the coach's instructions (copied to the simulator) included.
 */
@Tag("system")
@Timeout(value = 3, unit = TimeUnit.MINUTES)
@ExtendWith(KeepLogsOnFailure.class)
class EnginesAgreeSystemTest {
    static final double MINUTES = 0.5;
    /** Twelve processes on a shared machine: a shorter match. */
    static final double TWO_TEAMS_MINUTES = 0.25;

    @ParameterizedTest(name = "seed {0}, {1}")
    @CsvSource({"4, synchronized", "5, synchronized", "6, synchronized", "7, synchronized", "8, synchronized",
            "9, sequential", "10, sequential"})
    void processesAndInProcessWriteTheSameLog(long seed, String mode, TestInfo info) throws Exception {
        Path dir = SystemLogs.fresh(info);
        MatchConfig base = MatchConfig.lockstep(seed, MINUTES, dir)
                .with(b -> b.west(b.west().withMode(CoordinationMode.parse(mode))));
        assertEnginesAgree(base, dir);
    }

    @ParameterizedTest(name = "seed {0}, {1} west, coached east")
    @CsvSource({"11, dmod", "12, baseline"})
    void theCoachedTeamEastWritesTheSameLogOnBoth(long seed, String west, TestInfo info) throws Exception {
        Path dir = SystemLogs.fresh(info);
        MatchConfig base = MatchConfig.lockstep(seed, MINUTES, dir)
                .with(b -> b.west(SideSetup.parse(west, CoordinationMode.SYNCHRONIZED))
                .east(SideSetup.parse("coached", CoordinationMode.SYNCHRONIZED)));
        assertEnginesAgree(base, dir);
    }

    /**
     * A TeamBots team against the coached team: the simulator process hosts it as the in-process engine does, with
     * the side's {@code Math.random()} stream drawn from the match seed (FastBreak draws its lanes from it).
     */
    @ParameterizedTest(name = "seed {0}, coached west, {1} east")
    @CsvSource({"13, teambots:smasteams.FastBreak"})
    void aTeamBotsOpponentWritesTheSameLogOnBoth(long seed, String east, TestInfo info) throws Exception {
        Path dir = SystemLogs.fresh(info);
        MatchConfig base = MatchConfig.lockstep(seed, MINUTES, dir)
                .with(b -> b.east(SideSetup.parse(east, CoordinationMode.SYNCHRONIZED))
                        .teamPath(TeamBotsRcsSystemTest.TEAMS.toString()));
        assertEnginesAgree(base, dir);
    }

    /**
     * Coach against coach: two coaches, ten RCSs and one simulator, each team on its own ports and under its own
     * fresh secret, write the in-process engine's log, with both coaches' instructions on it.
     */
    @ParameterizedTest(name = "seed {0}, coached west against coached:--pass-policy=design east")
    @CsvSource({"13"})
    @Timeout(value = 10, unit = TimeUnit.MINUTES)
    void twoCoachedTeamsWriteTheSameLogOnBoth(long seed, TestInfo info) throws Exception {
        Path dir = SystemLogs.fresh(info);
        // twelve JVMs starting on a busy machine can starve a robot's heartbeat for seconds; an idle close would
        // then make it win its permit anew while the match starts. The engines' agreement is what is tested here.
        MatchConfig base = MatchConfig.lockstep(seed, TWO_TEAMS_MINUTES, dir).with(b -> b
                .west(SideSetup.parse("coached:--idle-ms=60000", CoordinationMode.SYNCHRONIZED))
                .east(SideSetup.parse("coached --pass-policy=design --idle-ms=60000", CoordinationMode.SYNCHRONIZED))
                .secret(SecretSource.fresh())
                // twelve JVMs start before the first tick: on a busy machine that alone takes a minute or more
                .matchTimeout(java.time.Duration.ofMinutes(6)));
        byte[] log = assertEnginesAgree(base, dir);
        String text = new String(log, java.nio.charset.StandardCharsets.US_ASCII);
        assertThat(text.lines().filter(l -> l.startsWith("CH 2;") && l.contains(";ID 6 ")))
                .as("the west coach's instructions").isNotEmpty();
        assertThat(text.lines().filter(l -> l.startsWith("CH 2;") && l.contains(";ID 11 ")))
                .as("the east coach's instructions").isNotEmpty();
        Path logs = dir.resolve("processes");
        Path west = logs.resolve(SecretSource.KEY_FILE);
        Path east = logs.resolve(SecretSource.EAST_KEY_FILE);
        assertThat(Files.readString(east).strip()).matches("[0-9a-f]{64}")
                .as("each team its own secret").isNotEqualTo(Files.readString(west).strip());
        String commands = Files.readString(logs.resolve("commands.txt"));
        // the simulator reads both; each team's coach and five RCSs read their own team's
        assertThat(commands.split(java.util.regex.Pattern.quote("--secret-file " + west), -1)).hasSize(8);
        assertThat(commands.split(java.util.regex.Pattern.quote("-secret-file " + east), -1)).hasSize(8);
    }

    /** Secure by default: the launcher's fresh team secret signs every frame and action, and changes nothing else. */
    @ParameterizedTest(name = "seed {0}, fresh team secret")
    @CsvSource({"4"})
    void aFreshTeamSecretPlaysTheSameMatch(long seed, TestInfo info) throws Exception {
        Path dir = SystemLogs.fresh(info);
        MatchConfig base = MatchConfig.lockstep(seed, MINUTES, dir).with(b -> b.secret(SecretSource.fresh()));
        assertEnginesAgree(base, dir);
        Path key = dir.resolve("processes").resolve(SecretSource.KEY_FILE);
        assertThat(Files.getPosixFilePermissions(key)).containsExactlyInAnyOrder(PosixFilePermission.OWNER_READ,
                PosixFilePermission.OWNER_WRITE);
        assertThat(Files.readString(key).strip()).matches("[0-9a-f]{64}");
        String commands = Files.readString(dir.resolve("processes").resolve("commands.txt"));
        assertThat(commands.split(java.util.regex.Pattern.quote("--secret-file " + key), -1))
                .as("the simulator, the coach and the five RCSs read it: %s", commands).hasSize(8);
    }

    /** Plays {@code base} on both engines, checks that the logs agree byte for byte, returns the log. */
    private static byte[] assertEnginesAgree(MatchConfig base, Path dir) throws Exception {
        MatchResult processes = SystemMatches.play(base.withLogDir(dir.resolve("processes"))
                .withRecord(dir.resolve("processes.log")));
        SystemMatches.assertCleanLogs(processes);
        MatchResult inproc = MatchEngineKind.INPROC.runner().play(base.withLogDir(dir.resolve("inproc"))
                .withRecord(dir.resolve("inproc.log")));

        byte[] a = Files.readAllBytes(dir.resolve("processes.log"));
        byte[] b = Files.readAllBytes(dir.resolve("inproc.log"));
        assertThat(a.length).as("the log has every tick").isGreaterThan(1000);
        // the coach's decisions are on both records (the same lines: the byte comparison below)
        assertThat(instructionLines(a)).as("instruction copies in the processes' log").isPositive();
        assertThat(instructionLines(b)).isEqualTo(instructionLines(a));
        assertThat(mismatchLine(a, b)).as("first differing line of %s and %s", dir.resolve("processes.log"),
                dir.resolve("inproc.log")).isEqualTo(-1);
        assertThat(inproc.summary().path("score")).isEqualTo(processes.summary().path("score"));
        assertThat(inproc.summary().path("actions_applied").asLong())
                .isEqualTo(processes.summary().path("actions_applied").asLong())
                .isEqualTo(Math.round(base.game().minutes() * 60 * 40) * MatchConfig.ROBOTS
                        * base.coachedSides().size());
        assertThat(inproc.summary().path("late_or_missing_actions").asLong()).isZero();
        return a;
    }

    /** The coach's instruction copies recorded ({@code CH 2} lines). */
    static long instructionLines(byte[] log) {
        return new String(log, java.nio.charset.StandardCharsets.US_ASCII).lines().filter(l -> l.startsWith("CH 2;"))
                .count();
    }

    /** The 1-based number of the first line where the two texts differ, or -1 when they are equal. */
    static int mismatchLine(byte[] a, byte[] b) {
        int line = 1;
        int n = Math.min(a.length, b.length);
        for (int i = 0; i < n; i++) {
            if (a[i] != b[i]) {
                return line;
            }
            if (a[i] == '\n') {
                line++;
            }
        }
        return a.length == b.length ? -1 : line;
    }
}
