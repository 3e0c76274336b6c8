package org.smas.match.league;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.smas.match.summary.JsonFiles;
import org.smas.match.tournament.Progress;

/** Real leagues on the in-process engine, with one of the teambots module's own TeamBots teams. */
class InProcessLeagueTest {
    /** The teambots module's own teams, compiled by its build. */
    private static final Path TEAMS = Path.of(System.getProperty("smas.root", ".."), "teambots", "target", "teams");

    @TempDir
    Path tmp;

    private final ByteArrayOutputStream err = new ByteArrayOutputStream();

    private int run(List<String> args) {
        PrintStream quiet = new PrintStream(new ByteArrayOutputStream(), true, StandardCharsets.UTF_8);
        return LeagueMain.commandLine(LeagueMain::engineMatches, quiet,
                new PrintStream(err, true, StandardCharsets.UTF_8), new Progress(quiet, false, System::nanoTime))
                .execute(args.toArray(String[]::new));
    }

    private List<String> league(Path out, String... more) {
        List<String> a = new ArrayList<>(List.of("--teams", "baseline", "dmod", "teambots:smasteams.FastBreak",
                "teambots:smasteams.ManMarking", "--team-path", TEAMS.toString(), "--seeds", "1-2", "--minutes", "0.5",
                "--both-sides", "--out", out.toString()));
        a.addAll(List.of(more));
        return a;
    }

    @Test
    void builtInAndTeamBotsTeamsMeetOnBothSidesWithTheSameFilesWhateverTheJobs() throws Exception {
        assertThat(run(league(tmp.resolve("one"), "--jobs", "1"))).as(err.toString()).isZero();
        assertThat(run(league(tmp.resolve("two"), "--jobs", "2"))).as(err.toString()).isZero();
        for (String f : LeagueMainTest.FILES) {
            assertThat(Files.readAllBytes(tmp.resolve("two").resolve(f))).as(f)
                    .isEqualTo(Files.readAllBytes(tmp.resolve("one").resolve(f)));
        }
        JsonNode j = JsonFiles.readObject(tmp.resolve("one/league.json"));
        assertThat(j.get("matches").asInt()).isEqualTo(24);
        for (JsonNode row : j.get("standings")) {
            assertThat(row.get("played").asInt()).isEqualTo(12);
        }
        List<String> csv = Files.readAllLines(tmp.resolve("one/league.csv"));
        assertThat(csv).hasSize(25).allSatisfy(line -> assertThat(line).doesNotContain(",failed,"));
        assertThat(csv).anyMatch(l -> l.startsWith("1,teambots:smasteams.FastBreak,baseline,ok,"))
                .anyMatch(l -> l.startsWith("2,dmod,teambots:smasteams.FastBreak,ok,"))
                .anyMatch(l -> l.startsWith("2,teambots:smasteams.ManMarking,teambots:smasteams.FastBreak,ok,"));
        assertThat(csv.subList(1, 25)).allSatisfy(l -> assertThat(l.split(",")[8]).isEqualTo("1200"));
    }

    @Test
    void theCoachedTeamPlaysWestAndItsPassesAreCounted() throws Exception {
        assertThat(run(List.of("--teams", "coached", "dmod", "--seeds", "1", "--minutes", "0.5", "--out",
                tmp.resolve("c").toString()))).as(err.toString()).isZero();
        List<String> csv = Files.readAllLines(tmp.resolve("c/league.csv"));
        assertThat(csv).hasSize(2);
        String[] row = csv.get(1).split(",");
        assertThat(row[1]).isEqualTo("coached");
        assertThat(Long.parseLong(row[9])).isGreaterThanOrEqualTo(Long.parseLong(row[10]));
    }

    @Test
    void theCoachedTeamPlaysEastToo() throws Exception {
        assertThat(run(List.of("--teams", "coached", "dmod", "--both-sides", "--seeds", "1", "--minutes", "0.5",
                "--out", tmp.resolve("e").toString()))).as(err.toString()).isZero();
        List<String> csv = Files.readAllLines(tmp.resolve("e/league.csv"));
        assertThat(csv).hasSize(3);
        assertThat(csv.subList(1, 3)).anySatisfy(r -> assertThat(r.split(",")[2]).isEqualTo("coached"));
    }

    @Test
    void theCoachedTeamMeetsATeamBotsTeamOnBothSides() throws Exception {
        assertThat(run(List.of("--teams", "coached", "teambots:smasteams.ManMarking", "--team-path", TEAMS.toString(),
                "--both-sides", "--seeds", "1", "--minutes", "1", "--out", tmp.resolve("tb").toString())))
                .as(err.toString()).isZero();
        List<String> csv = Files.readAllLines(tmp.resolve("tb/league.csv"));
        assertThat(csv).hasSize(3);
        assertThat(csv.subList(1, 3)).allSatisfy(l -> assertThat(l).doesNotContain(",failed,"))
                .anySatisfy(l -> assertThat(l).startsWith("1,coached,teambots:smasteams.ManMarking,ok,"))
                .anySatisfy(l -> assertThat(l).startsWith("1,teambots:smasteams.ManMarking,coached,ok,"));
        assertThat(Files.readString(tmp.resolve("tb/league.md"))).contains("coached");
    }

    @Test
    void twoCoachedTeamsMeetOnBothSides() throws Exception {
        assertThat(run(List.of("--teams", "coached", "coached:--pass-policy=design", "--both-sides", "--seeds", "1",
                "--minutes", "0.25", "--out", tmp.resolve("cc").toString()))).as(err.toString()).isZero();
        List<String> csv = Files.readAllLines(tmp.resolve("cc/league.csv"));
        assertThat(csv).hasSize(3);
    }

    @Test
    void aPairingTheEnginesCannotPlayIsRefusedNamingThePair() {
        assertThat(run(List.of("--teams", "dmod", "teambots:NoSuchTeam", "--team-path", TEAMS.toString(), "--out",
                tmp.resolve("n").toString()))).isEqualTo(2);
        // every TeamBots team is loaded once before any fixture: a missing class is refused by name at once
        assertThat(err.toString(StandardCharsets.UTF_8)).contains("before kick-off: team NoSuchTeam refused: class "
                + "NoSuchTeam");
        assertThat(run(List.of("--teams", "dmod", "teambots:smasteams.FastBreak", "--out",
                tmp.resolve("t").toString()))).isEqualTo(2);
        assertThat(err.toString(StandardCharsets.UTF_8)).contains("needs --team-path");
        assertThat(tmp.resolve("n")).doesNotExist();
        assertThat(tmp.resolve("t")).doesNotExist();
    }
}
