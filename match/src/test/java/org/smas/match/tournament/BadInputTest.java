package org.smas.match.tournament;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/** Bad input is refused with one line and exit 2 before any match starts. */
class BadInputTest {
    @TempDir
    Path tmp;

    private TournamentTest.Run refused(String... args) {
        FakeRunner runner = new FakeRunner();
        List<String> a = new ArrayList<>(List.of("--out", tmp.resolve("t").toString()));
        a.addAll(List.of(args));
        TournamentTest.Run r = TournamentTest.run(runner, a.toArray(String[]::new));
        assertThat(r.exit()).as(String.join(" ", args) + ": " + r.err()).isEqualTo(2);
        assertThat(runner.calls.get()).isZero();
        assertThat(r.err().strip()).as("one line").doesNotContain("\n").startsWith("smas tournament");
        assertThat(tmp.resolve("t/plan.json")).doesNotExist();
        return r;
    }

    @ParameterizedTest
    @ValueSource(strings = {
        "--seeds 5-3", "--seeds 0", "--seeds x", "--shard 3/2", "--shard 0/4", "--shard 2",
        "--west nobody", "--east coached:--formation=sideways", "--engine warp", "--jobs 0", "--minutes 0",
        "--minutes -1", "--mode sideways", "--faults garbage=1", "--pass-policy nonsense", "--hysteresis lots",
        "--frobnicate", "--west baseline --hysteresis 3", "--coach-arg=--no-such-option",
        "--compare coached", "--west coached --compare coached baseline", "--timeout 0", "--timeout soon",
        "--side up", "--side east --west coached:--bogus=1", "--side east --east dmod --hysteresis 3", "--west teambots"})
    void isRefused(String args) {
        refused(args.split(" "));
    }

    @Test
    void aCoachedOpponentMeetsTheCoachedTeam() {
        FakeRunner runner = new FakeRunner();
        TournamentTest.Run r = TournamentTest.run(runner, "--out", tmp.resolve("cc").toString(), "--seeds", "1-2",
                "--east", "coached:--pass-policy=design");
        assertThat(r.exit()).as(r.err()).isZero();
        assertThat(runner.configs).hasSize(2).allSatisfy(c -> {
            assertThat(c.coachedSides()).hasSize(2);
            assertThat(c.east().coachArgs()).contains("--pass-policy=design");
            assertThat(c.west().coachArgs()).doesNotContain("--pass-policy=design");
        });
    }

    @Test
    void aBadComparisonSideIsRefused() {
        refused("--compare", "coached", "coached --bogus 1");
        refused("--compare", "coached", "baseline --pass-policy smart");
        refused("--compare", "coached", "coached");
        refused("--compare", "coached", "remote");
        refused("--compare", "coached", "sideways");
        refused("--compare", "coached", "coached --mode diagonal");
    }

    @Test
    void theReasonIsNamed() {
        assertThat(refused("--seeds", "5-3").err()).contains("5-3 is empty");
        assertThat(refused("--shard", "3/2").err()).contains("shard 3/2 does not exist");
        assertThat(refused("--east", "coached:--formation=sideways").err()).contains("sideways");
        assertThat(refused("--side", "north").err()).contains("--side must be west or east");
        assertThat(refused("--west", "martians").err()).contains("coached[:OPTIONS], baseline, dmod or teambots:CLASS");
        assertThat(refused("--side", "east", "--east", "coached", "--compare", "coached", "baseline").err())
                .contains("--east and --compare do not go together");
    }

    @Test
    void aFolderThatHoldsATournamentIsNotOverwritten() throws Exception {
        Files.createDirectories(tmp.resolve("t"));
        Files.writeString(tmp.resolve("t/plan.json"), "{}");
        FakeRunner runner = new FakeRunner();
        TournamentTest.Run r = TournamentTest.run(runner, "--out", tmp.resolve("t").toString(), "--seeds", "2");
        assertThat(r.exit()).isEqualTo(2);
        assertThat(r.err()).contains("already holds a tournament");
        assertThat(runner.calls.get()).isZero();
    }

    @Test
    void mergeRefusesShardsThatDoNotMakeOneTournament() throws Exception {
        Path a = tmp.resolve("a");
        Path b = tmp.resolve("b");
        Path c = tmp.resolve("c");
        TournamentTest.run(new FakeRunner(), "--seeds", "6", "--shard", "1/3", "--out", a.toString());
        TournamentTest.run(new FakeRunner(), "--seeds", "6", "--shard", "2/3", "--out", b.toString());
        TournamentTest.run(new FakeRunner(), "--seeds", "7", "--shard", "3/3", "--out", c.toString());
        TournamentTest.Run missing = TournamentTest.run(new FakeRunner(), "merge", "--out", tmp.resolve("m1").toString(),
                a.toString(), b.toString());
        assertThat(missing.exit()).isEqualTo(2);
        assertThat(missing.err()).contains("shards missing: 3/3");
        TournamentTest.Run twice = TournamentTest.run(new FakeRunner(), "merge", "--out", tmp.resolve("m2").toString(),
                a.toString(), a.toString(), b.toString());
        assertThat(twice.exit()).isEqualTo(2);
        assertThat(twice.err()).contains("given twice");
        TournamentTest.Run other = TournamentTest.run(new FakeRunner(), "merge", "--out", tmp.resolve("m3").toString(),
                a.toString(), b.toString(), c.toString());
        assertThat(other.exit()).isEqualTo(2);
        assertThat(other.err()).contains("different tournament");
        TournamentTest.Run none = TournamentTest.run(new FakeRunner(), "merge", "--out", tmp.resolve("m4").toString(),
                tmp.resolve("nothing").toString());
        assertThat(none.exit()).isEqualTo(2);
        assertThat(none.err()).contains("holds no tournament");
    }

    @Test
    void mergeRefusesAnUnfinishedShard() throws Exception {
        Path a = tmp.resolve("a");
        Path b = tmp.resolve("b");
        TournamentTest.run(new FakeRunner(), "--seeds", "6", "--shard", "1/2", "--out", a.toString());
        TournamentTest.run(new FakeRunner(), "--seeds", "6", "--shard", "2/2", "--out", b.toString());
        Files.delete(b.resolve("matches/coached-4.json"));
        TournamentTest.Run r = TournamentTest.run(new FakeRunner(), "merge", "--out", tmp.resolve("m").toString(),
                a.toString(), b.toString());
        assertThat(r.exit()).isEqualTo(2);
        assertThat(r.err()).contains("not complete: no result for coached seed 4");
    }
}
