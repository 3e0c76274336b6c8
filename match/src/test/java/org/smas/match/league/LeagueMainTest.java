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
import picocli.CommandLine;
import org.junit.jupiter.api.io.TempDir;
import org.smas.match.summary.JsonFiles;
import org.smas.match.tournament.Progress;

/** The league command with made-up matches: its files, its refusals, and the same files whatever the jobs and shards. */
class LeagueMainTest {
    static final List<String> FILES = List.of("league.json", "league.csv", "league.md", "standings.png",
            "head-to-head.png", "plan.json", "failures.json");

    @TempDir
    Path tmp;

    final ByteArrayOutputStream err = new ByteArrayOutputStream();
    FakeMatches fake = new FakeMatches("nobody");

    int run(String... args) {
        PrintStream quiet = new PrintStream(new ByteArrayOutputStream(), true, StandardCharsets.UTF_8);
        return LeagueMain.commandLine((plan, path, tuning) -> fake, quiet,
                new PrintStream(err, true, StandardCharsets.UTF_8), new Progress(quiet, false, System::nanoTime))
                .execute(args);
    }

    List<String> league(Path out, String... more) {
        List<String> a = new ArrayList<>(List.of("--teams", "coached", "baseline", "dmod", "--seeds", "1-5",
                "--minutes", "1", "--both-sides", "--out", out.toString()));
        a.addAll(List.of(more));
        return a;
    }

    @Test
    void sameFilesWhateverTheJobsAndHoweverShardedAndMerged() throws Exception {
        assertThat(run(league(tmp.resolve("one"), "--jobs", "1").toArray(String[]::new))).as(err.toString()).isZero();
        assertThat(run(league(tmp.resolve("four"), "--jobs", "4").toArray(String[]::new))).isZero();
        List<String> merge = new ArrayList<>(List.of("merge", "--out", tmp.resolve("merged").toString()));
        for (int k = 3; k >= 1; k--) {
            Path shard = tmp.resolve("shard" + k);
            assertThat(run(league(shard, "--jobs", "3", "--shard", k + "/3").toArray(String[]::new))).isZero();
            merge.add(shard.toString());
        }
        assertThat(run(merge.toArray(String[]::new))).as(err.toString()).isZero();
        for (String f : FILES) {
            byte[] expected = Files.readAllBytes(tmp.resolve("one").resolve(f));
            assertThat(Files.readAllBytes(tmp.resolve("four").resolve(f))).as("--jobs 4 " + f).isEqualTo(expected);
            assertThat(Files.readAllBytes(tmp.resolve("merged").resolve(f))).as("merged " + f).isEqualTo(expected);
        }
        assertThat(fake.calls).hasValue(3 * 30);
    }

    @Test
    void leagueJsonHoldsTheStandingsInTableOrderAndTheHeadToHead() throws Exception {
        assertThat(run(league(tmp.resolve("l"), "--jobs", "2").toArray(String[]::new))).isZero();
        JsonNode j = JsonFiles.readObject(tmp.resolve("l/league.json"));
        JsonNode s = j.get("standings");
        assertThat(s).hasSize(3);
        int matches = 0;
        for (int i = 0; i < 3; i++) {
            JsonNode row = s.get(i);
            assertThat(row.get("played").asInt()).isEqualTo(20);
            assertThat(row.get("won").asInt() + row.get("drawn").asInt() + row.get("lost").asInt()).isEqualTo(20);
            assertThat(row.get("points").asInt()).isEqualTo(3 * row.get("won").asInt() + row.get("drawn").asInt());
            assertThat(row.get("rating_ci").get(0).asDouble()).isLessThanOrEqualTo(row.get("rating").asDouble());
            assertThat(row.get("rating_ci").get(1).asDouble()).isGreaterThanOrEqualTo(row.get("rating").asDouble());
            if (i > 0) {
                assertThat(row.get("points").asInt()).isLessThanOrEqualTo(s.get(i - 1).get("points").asInt());
            }
            matches += row.get("played").asInt();
        }
        assertThat(matches).isEqualTo(2 * j.get("matches").asInt());
        assertThat(j.get("head_to_head")).hasSize(6);
        JsonNode cell = j.get("head_to_head").get(0);
        assertThat(cell.get("team").asText()).isEqualTo("coached");
        assertThat(cell.get("opponent").asText()).isEqualTo("baseline");
        assertThat(cell.get("played").asInt()).isEqualTo(10);
        assertThat(cell.get("west").get("played").asInt() + cell.get("east").get("played").asInt()).isEqualTo(10);
        assertThat(j.get("targets").toString()).contains("coached finishes first", "on each side", "baseline goal");
        List<String> csv = Files.readAllLines(tmp.resolve("l/league.csv"));
        assertThat(csv).hasSize(31);
        assertThat(csv.get(0)).startsWith("seed,west,east,status,goals_west,goals_east,score,result,ticks");
        assertThat(csv.get(1)).startsWith("1,coached,baseline,ok,");
        String md = Files.readString(tmp.resolve("l/league.md"));
        assertThat(md).contains("## Standings", "## Head to head", "Bradley–Terry", "## Targets");
    }

    @Test
    void aPairTheEnginesCannotPlayIsRefusedBeforeAnythingStarts() {
        fake = new FakeMatches("coached");
        assertThat(run(league(tmp.resolve("r")).toArray(String[]::new))).isEqualTo(2);
        assertThat(err.toString(StandardCharsets.UTF_8).trim())
                .isEqualTo("smas league: baseline (west) v coached (east): cannot play east yet");
        assertThat(fake.calls).hasValue(0);
        assertThat(tmp.resolve("r")).doesNotExist();
    }

    @Test
    void badValuesFailBeforeAnythingStarts() {
        assertThat(run("--teams", "dmod", "--out", tmp.resolve("a").toString())).isEqualTo(2);
        assertThat(run("--teams", "dmod", "dmod", "--out", tmp.resolve("b").toString())).isEqualTo(2);
        assertThat(run("--teams", "dmod", "robots", "--out", tmp.resolve("c").toString())).isEqualTo(2);
        assertThat(run("--teams", "dmod", "baseline", "--seeds", "5-1", "--out", tmp.resolve("d").toString()))
                .isEqualTo(2);
        assertThat(run("--teams", "dmod", "baseline", "--shard", "3/2", "--out", tmp.resolve("e").toString()))
                .isEqualTo(2);
        assertThat(run("--teams", "dmod", "baseline", "--jobs", "0", "--out", tmp.resolve("f").toString()))
                .isEqualTo(2);
        assertThat(fake.calls).hasValue(0);
        assertThat(err.toString(StandardCharsets.UTF_8)).contains("at least two", "named twice", "robots",
                "empty", "does not exist", "--jobs");
    }

    @Test
    void aFailedMatchIsReportedAndTheOthersPlayed() throws Exception {
        fake = new FakeMatches("nobody", 2L);
        assertThat(run(league(tmp.resolve("f")).toArray(String[]::new))).isEqualTo(1);
        JsonNode j = JsonFiles.readObject(tmp.resolve("f/league.json"));
        assertThat(j.get("matches").asInt()).isEqualTo(24);
        assertThat(j.get("failed").asInt()).isEqualTo(6);
        assertThat(Files.readString(tmp.resolve("f/league.csv"))).contains("2,coached,baseline,failed,");
        assertThat(err.toString(StandardCharsets.UTF_8)).contains("seed 2 failed: the match stopped at tick 7");
    }

    @Test
    void mergeRefusesMissingShardsAndOtherLeagues() {
        assertThat(run(league(tmp.resolve("s1"), "--shard", "1/2").toArray(String[]::new))).isZero();
        assertThat(run("merge", "--out", tmp.resolve("m").toString(), tmp.resolve("s1").toString())).isEqualTo(2);
        assertThat(err.toString(StandardCharsets.UTF_8)).contains("shards missing: 2/2");
        List<String> other = new ArrayList<>(List.of("--teams", "baseline", "dmod", "--seeds", "1-5", "--shard", "2/2",
                "--out", tmp.resolve("s2").toString()));
        assertThat(run(other.toArray(String[]::new))).isZero();
        assertThat(run("merge", "--out", tmp.resolve("m").toString(), tmp.resolve("s1").toString(),
                tmp.resolve("s2").toString())).isEqualTo(2);
        assertThat(err.toString(StandardCharsets.UTF_8)).contains("is a different league");
    }

    @Test
    void mergeRefusesAShardTwiceAndAFolderHoldingALeagueAsTheTournamentsDoes() {
        assertThat(run(league(tmp.resolve("s1"), "--shard", "1/2").toArray(String[]::new))).isZero();
        assertThat(run("merge", "--out", tmp.resolve("m").toString(), tmp.resolve("s1").toString(),
                tmp.resolve("s1").toString())).isEqualTo(2);
        assertThat(err.toString(StandardCharsets.UTF_8)).contains("smas league merge: shard 1/2 given twice");
        assertThat(run("merge", "--out", tmp.resolve("s1").toString(), tmp.resolve("s1").toString())).isEqualTo(2);
        assertThat(err.toString(StandardCharsets.UTF_8)).contains("already holds a league");
        // one skeleton: the league's merge and the tournament's are the same command over their own results
        CommandLine league = LeagueMain.commandLine((p, path, t) -> fake, System.out, System.err,
                new Progress(System.out, false, System::nanoTime));
        CommandLine tournament = org.smas.match.tournament.TournamentMain.commandLine(e -> null, System.out,
                System.err, new Progress(System.out, false, System::nanoTime));
        for (CommandLine c : List.of(league, tournament)) {
            Object merge = c.getSubcommands().get("merge").getCommand();
            assertThat(merge).isInstanceOf(org.smas.match.tournament.ShardMerge.class);
        }
    }
}
