package org.smas.match.tournament;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.smas.match.launch.MatchConfig;
import org.smas.protocol.CoordinationMode;
import org.smas.sim.ClockMode;
import org.smas.sim.play.TeamKind;
import org.smas.match.summary.JsonFiles;

class TournamentTest {
    @TempDir
    Path tmp;

    /** One run of the command line: exit code and what it printed. */
    record Run(int exit, String out, String err) {
    }

    static Run run(FakeRunner runner, String... args) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        PrintStream o = new PrintStream(out, true, StandardCharsets.UTF_8);
        PrintStream e = new PrintStream(err, true, StandardCharsets.UTF_8);
        int exit = TournamentMain.commandLine(engine -> runner, o, e, new Progress(o, false, () -> 0L)).execute(args);
        return new Run(exit, out.toString(StandardCharsets.UTF_8), err.toString(StandardCharsets.UTF_8));
    }

    static String read(Path p) throws Exception {
        return Files.readString(p);
    }

    static String[] args(Path out, String... more) {
        List<String> a = new ArrayList<>(List.of("--seeds", "1-12", "--minutes", "0.5", "--out", out.toString()));
        a.addAll(List.of(more));
        return a.toArray(String[]::new);
    }

    @Test
    void aTournamentWritesOneSummaryPerMatchAndTheTables() throws Exception {
        FakeRunner runner = new FakeRunner();
        Path out = tmp.resolve("t");
        Run r = run(runner, args(out, "--jobs", "2"));
        assertThat(r.exit()).as(r.err()).isZero();
        assertThat(runner.calls.get()).isEqualTo(12);
        try (Stream<Path> s = Files.list(out.resolve("matches"))) {
            assertThat(s.count()).isEqualTo(12);
        }
        JsonNode m7 = JsonFiles.readObject(out.resolve("matches/coached-7.json"));
        assertThat(m7.path("seed").asLong()).isEqualTo(7);
        assertThat(m7.path("west").asText()).isEqualTo("remote");
        assertThat(m7.path("east").asText()).isEqualTo("dmod");
        assertThat(m7.path("team").asText()).isEqualTo("coached");
        assertThat(Files.isDirectory(out.resolve("logs/coached-7"))).isTrue();
        List<String> csv = Files.readAllLines(out.resolve("matches.csv"));
        assertThat(csv).hasSize(13);
        assertThat(csv.get(0)).startsWith("team,seed,status,west,east,goals_for,goals_against,result");
        assertThat(csv.get(7)).startsWith("coached,7,ok,remote,dmod,");
        for (String png : List.of("goals.png", "passes.png", "results.png")) {
            assertThat(Files.size(out.resolve(png))).as(png).isPositive();
        }
        assertThat(read(out.resolve("tournament.md"))).contains("| coached | 12 | 0 |");

        JsonNode agg = JsonFiles.readObject(out.resolve("aggregate.json"));
        JsonNode team = agg.path("teams").get(0);
        assertThat(team.path("matches").asInt()).isEqualTo(12);
        // the aggregate equals the sums over the CSV's rows
        int gf = 0;
        int ga = 0;
        int wins = 0;
        for (String line : csv.subList(1, csv.size())) {
            String[] f = line.split(",");
            gf += Integer.parseInt(f[5]);
            ga += Integer.parseInt(f[6]);
            wins += f[7].equals("W") ? 1 : 0;
        }
        assertThat(team.path("goals_for").asInt()).isEqualTo(gf);
        assertThat(team.path("goals_against").asInt()).isEqualTo(ga);
        assertThat(team.path("wins").asInt()).isEqualTo(wins);
        assertThat(team.path("wins").asInt() + team.path("draws").asInt() + team.path("losses").asInt()).isEqualTo(12);
        assertThat(agg.path("tournament").path("seeds").asText()).isEqualTo("1-12");
        assertThat(agg.path("tournament").path("shard").asText()).isEqualTo("1/1");
    }

    @Test
    void everyMatchGetsItsOwnConfigurationAndLogFolder() throws Exception {
        FakeRunner runner = new FakeRunner();
        Path out = tmp.resolve("t");
        Run r = run(runner, args(out, "--east", "baseline", "--pass-policy", "smart", "--mode", "sequential"));
        assertThat(r.exit()).as(r.err()).isZero();
        assertThat(runner.configs).hasSize(12);
        assertThat(runner.configs.stream().map(c -> c.outputs().logDir()).distinct()).hasSize(12);
        for (MatchConfig c : runner.configs) {
            assertThat(c.outputs().logDir()).isEqualTo(out.resolve("logs").resolve("coached-" + c.game().seed()));
            assertThat(c.game().clock()).isEqualTo(ClockMode.LOCKSTEP);
            assertThat(c.game().minutes()).isEqualTo(0.5);
            assertThat(c.east().kind()).isEqualTo(TeamKind.BASELINE);
            assertThat(c.west().mode()).isEqualTo(CoordinationMode.SEQUENTIAL);
            assertThat(c.west().coachArgs()).containsExactly("--pass-policy", "smart");
        }
    }

    @Test
    void runTimeSettingsReachEveryMatchButNotThePlan() throws Exception {
        FakeRunner runner = new FakeRunner();
        Path out = tmp.resolve("t");
        Run r = run(runner, args(out, "--record", "--timeout", "77", "--java-opts", "-Xmx256m -Xss1m",
                "--rcs-java-opts", "-Xmx64m"));
        assertThat(r.exit()).as(r.err()).isZero();
        for (MatchConfig c : runner.configs) {
            assertThat(c.outputs().record()).isEqualTo(c.outputs().logDir().resolve("match.log"));
            assertThat(c.waits().matchTimeout()).isEqualTo(java.time.Duration.ofSeconds(77));
            assertThat(c.processes().javaOpts()).containsExactly("-Xmx256m", "-Xss1m");
            assertThat(c.processes().rcsJavaOpts()).containsExactly("-Xmx64m");
        }
        Path plain = tmp.resolve("plain");
        assertThat(run(new FakeRunner(), args(plain)).exit()).isZero();
        assertThat(read(out.resolve("aggregate.json"))).isEqualTo(read(plain.resolve("aggregate.json")));
        assertThat(read(out.resolve("plan.json"))).isEqualTo(read(plain.resolve("plan.json")));
    }

    @Test
    void shardsMergedGiveTheUnshardedTournamentByteForByte() throws Exception {
        Path whole = tmp.resolve("whole");
        assertThat(run(new FakeRunner(), args(whole)).exit()).isZero();
        List<String> merge = new ArrayList<>(List.of("merge", "--out", tmp.resolve("merged").toString()));
        int calls = 0;
        for (int k = 1; k <= 3; k++) {
            Path shard = tmp.resolve("shard" + k);
            FakeRunner runner = new FakeRunner();
            Run r = run(runner, args(shard, "--shard", k + "/3"));
            assertThat(r.exit()).as(r.err()).isZero();
            calls += runner.calls.get();
            merge.add(shard.toString());
        }
        assertThat(calls).isEqualTo(12);
        Run m = run(new FakeRunner(), merge.toArray(String[]::new));
        assertThat(m.exit()).as(m.err()).isZero();
        Path merged = tmp.resolve("merged");
        for (String f : List.of("aggregate.json", "matches.csv", "tournament.md", "plan.json")) {
            assertThat(read(merged.resolve(f))).as(f).isEqualTo(read(whole.resolve(f)));
        }
        JsonNode shard1 = JsonFiles.readObject(tmp.resolve("shard1/aggregate.json"));
        assertThat(shard1.path("tournament").path("shard").asText()).isEqualTo("1/3");
        assertThat(shard1.path("teams").get(0).path("matches").asInt()).isEqualTo(4);
        try (Stream<Path> s = Files.list(merged.resolve("matches"))) {
            assertThat(s.count()).isEqualTo(12);
        }
    }

    @Test
    void theNumberOfJobsDoesNotChangeTheResult() throws Exception {
        Path one = tmp.resolve("one");
        Path four = tmp.resolve("four");
        assertThat(run(new FakeRunner(), args(one, "--jobs", "1")).exit()).isZero();
        assertThat(run(new FakeRunner(), args(four, "--jobs", "4")).exit()).isZero();
        assertThat(read(four.resolve("aggregate.json"))).isEqualTo(read(one.resolve("aggregate.json")));
        assertThat(read(four.resolve("matches.csv"))).isEqualTo(read(one.resolve("matches.csv")));
    }

    @Test
    void aFailedMatchIsReportedWithItsSeedAndLogsAndTheOthersArePlayed() throws Exception {
        FakeRunner runner = new FakeRunner(5L);
        Path out = tmp.resolve("t");
        Run r = run(runner, args(out));
        assertThat(r.exit()).isEqualTo(1);
        assertThat(runner.calls.get()).isEqualTo(12);
        Path logs = out.resolve("logs").resolve("coached-5").toAbsolutePath();
        assertThat(r.err()).contains("coached seed 5 FAILED (logs: " + logs + "): coach exited with 3")
                .contains("1 of 12 matches failed");
        try (Stream<Path> s = Files.list(out.resolve("matches"))) {
            assertThat(s.map(p -> p.getFileName().toString())).hasSize(11).doesNotContain("coached-5.json");
        }
        JsonNode team = JsonFiles.readObject(out.resolve("aggregate.json")).path("teams").get(0);
        assertThat(team.path("matches").asInt()).isEqualTo(11);
        assertThat(team.path("failed").asInt()).isEqualTo(1);
        assertThat(team.path("failed_seeds").toString()).isEqualTo("[5]");
        assertThat(Files.readAllLines(out.resolve("matches.csv"))).contains("coached,5,failed,remote,dmod,,,,,,,,,,,,,");
        JsonNode failures = JsonFiles.MAPPER.readTree(out.resolve("failures.json").toFile());
        assertThat(failures.get(0).path("log_dir").asText()).isEqualTo(logs.toString());
        assertThat(read(out.resolve("tournament.md"))).contains("## Failed matches", "coached seed 5");
    }

    @Test
    void aRunnerThatThrowsSomethingElseIsAFailedMatchNamedByTheException() throws Exception {
        FakeRunner fake = new FakeRunner();
        org.smas.match.MatchRunner runner = c -> {
            if (c.game().seed() == 2) {
                throw new IllegalStateException("no robots");
            }
            return fake.play(c);
        };
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        PrintStream o = new PrintStream(new ByteArrayOutputStream(), true, StandardCharsets.UTF_8);
        int exit = TournamentMain.commandLine(engine -> runner, o, new PrintStream(err, true, StandardCharsets.UTF_8),
                new Progress(o, false, () -> 0L)).execute("--seeds", "1-3", "--out", tmp.resolve("t").toString());
        assertThat(exit).isEqualTo(1);
        assertThat(fake.calls.get()).isEqualTo(2);
        assertThat(err.toString(StandardCharsets.UTF_8)).contains("coached seed 2 FAILED")
                .contains("IllegalStateException: no robots");
    }

    @Test
    void resumePlaysOnlyTheMatchesNotYetPlayed() throws Exception {
        Path out = tmp.resolve("t");
        assertThat(run(new FakeRunner(5L, 9L), args(out)).exit()).isEqualTo(1);
        Files.delete(out.resolve("matches/coached-11.json")); // as if the run had stopped before it
        Files.writeString(out.resolve("matches/coached-12.json"), "{\"seed\": 1"); // half written
        FakeRunner again = new FakeRunner();
        Run r = run(again, args(out, "--resume"));
        assertThat(r.exit()).as(r.err()).isZero();
        assertThat(again.configs.stream().map(c -> c.game().seed())).containsExactlyInAnyOrder(5L, 9L, 11L, 12L);
        assertThat(r.out()).contains("resuming: 8 of 12 matches already played");
        Path clean = tmp.resolve("clean");
        assertThat(run(new FakeRunner(), args(clean)).exit()).isZero();
        for (String f : List.of("aggregate.json", "matches.csv", "tournament.md", "failures.json")) {
            assertThat(read(out.resolve(f))).as(f).isEqualTo(read(clean.resolve(f)));
        }
    }

    @Test
    void resumeRefusesAnotherTournament() throws Exception {
        Path out = tmp.resolve("t");
        assertThat(run(new FakeRunner(), args(out)).exit()).isZero();
        FakeRunner again = new FakeRunner();
        Run r = run(again, args(out, "--resume", "--east", "baseline"));
        assertThat(r.exit()).isEqualTo(2);
        assertThat(r.err()).contains("holds another tournament");
        assertThat(again.calls.get()).isZero();
        assertThat(run(again, args(out, "--resume")).exit()).isZero();
        assertThat(again.calls.get()).isZero();
    }

    @Test
    void failuresSurviveAMergeAndKeepItsExitStatus() throws Exception {
        List<String> merge = new ArrayList<>(List.of("merge", "--out", tmp.resolve("merged").toString()));
        for (int k = 1; k <= 2; k++) {
            Path shard = tmp.resolve("shard" + k);
            run(new FakeRunner(5L), args(shard, "--shard", k + "/2"));
            merge.add(shard.toString());
        }
        Path whole = tmp.resolve("whole");
        assertThat(run(new FakeRunner(5L), args(whole)).exit()).isEqualTo(1);
        Run m = run(new FakeRunner(), merge.toArray(String[]::new));
        assertThat(m.exit()).isEqualTo(1);
        assertThat(m.err()).contains("coached seed 5 FAILED");
        assertThat(read(tmp.resolve("merged/aggregate.json"))).isEqualTo(read(whole.resolve("aggregate.json")));
    }

    @Test
    void aComparisonPlaysBothTeamsOnTheSameSeedsAndReportsTheDifference() throws Exception {
        FakeRunner runner = new FakeRunner();
        Path out = tmp.resolve("t");
        Run r = run(runner, "--seeds", "1-12", "--minutes", "0.5", "--out", out.toString(), "--hysteresis", "3",
                "--compare", "coached", "coached --pass-policy smart");
        assertThat(r.exit()).as(r.err()).isZero();
        assertThat(runner.calls.get()).isEqualTo(24);
        assertThat(runner.configs.stream().filter(c -> c.west().coachArgs().equals(List.of("--hysteresis", "3")))).hasSize(12);
        assertThat(runner.configs.stream().filter(c -> c.west().coachArgs()
                .equals(List.of("--hysteresis", "3", "--pass-policy", "smart")))).hasSize(12);
        assertThat(out.resolve("matches/coached_pass-policy_smart-3.json")).exists();
        assertThat(out.resolve("logs/coached_pass-policy_smart-3")).isDirectory();
        JsonNode c = JsonFiles.readObject(out.resolve("aggregate.json")).path("comparison");
        assertThat(c.path("a").asText()).isEqualTo("coached");
        assertThat(c.path("b").asText()).isEqualTo("coached --pass-policy smart");
        JsonNode goals = null;
        for (JsonNode m : c.path("metrics")) {
            if (m.path("metric").asText().equals("goals_for")) {
                goals = m;
            }
        }
        assertThat(goals).isNotNull();
        // the fake's smart team scores one more on seeds 3, 6, 9, 12 and the same on the others
        assertThat(goals.path("pairs").asInt()).isEqualTo(12);
        assertThat(goals.path("mean_diff").asDouble()).isEqualTo(-4.0 / 12, org.assertj.core.api.Assertions.within(1e-4));
        assertThat(goals.path("wilcoxon").path("n").asInt()).isEqualTo(4);
        assertThat(goals.path("wilcoxon").path("zeros").asInt()).isEqualTo(8);
        assertThat(goals.path("wilcoxon").path("w_minus").asDouble()).isEqualTo(10);
        double lo = goals.path("ci95").get(0).asDouble();
        double hi = goals.path("ci95").get(1).asDouble();
        assertThat(lo).isLessThanOrEqualTo(-4.0 / 12).isGreaterThanOrEqualTo(-1);
        assertThat(hi).isGreaterThanOrEqualTo(-4.0 / 12).isLessThanOrEqualTo(0);
        assertThat(read(out.resolve("tournament.md"))).contains("## coached vs coached --pass-policy smart");
    }

    @Test
    void aComparisonSideMayBeWrittenWithAColon() throws Exception {
        FakeRunner runner = new FakeRunner();
        Run r = run(runner, "--seeds", "2", "--out", tmp.resolve("t").toString(), "--compare", "coached",
                "coached:--hysteresis=1000");
        assertThat(r.exit()).as(r.err()).isZero();
        assertThat(runner.configs.stream().map(c -> c.west().coachArgs()))
                .containsOnly(List.of(), List.of("--hysteresis", "1000"));
        assertThat(tmp.resolve("t/matches/coached_hysteresis-1000-2.json")).exists();
    }

    @Test
    void coachedAgainstBaselineComparesTwoDifferentTeams() throws Exception {
        FakeRunner runner = new FakeRunner();
        Run r = run(runner, "--seeds", "3", "--out", tmp.resolve("t").toString(), "--compare", "coached", "baseline");
        assertThat(r.exit()).as(r.err()).isZero();
        assertThat(runner.configs.stream().map(c -> c.west().kind())).containsOnly(TeamKind.REMOTE, TeamKind.BASELINE);
        assertThat(tmp.resolve("t/matches/baseline-3.json")).exists();
    }
}
