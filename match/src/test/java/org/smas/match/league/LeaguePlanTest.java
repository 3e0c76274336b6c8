package org.smas.match.league;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.List;
import org.junit.jupiter.api.Test;
import org.smas.match.MatchEngineKind;
import org.smas.match.tournament.SeedRange;
import org.smas.match.tournament.Shard;
import org.smas.match.tournament.TeamOptions;

class LeaguePlanTest {
    static List<LeagueTeam> teams(String... names) {
        return java.util.Arrays.stream(names).map(n -> LeagueTeam.parse(n, new TeamOptions())).toList();
    }

    static LeaguePlan plan(boolean bothSides, Shard shard, String... names) {
        return new LeaguePlan(teams(names), new SeedRange(1, 4), 1, bothSides, shard, MatchEngineKind.INPROC);
    }

    @Test
    void everyOrderedPairPlaysEverySeedOnceWithBothSides() {
        List<Fixture> f = plan(true, Shard.WHOLE, "coached", "baseline", "dmod").fixtures();
        assertThat(f).hasSize(4 * 6);
        for (long seed = 1; seed <= 4; seed++) {
            long s = seed;
            List<String> pairs = f.stream().filter(x -> x.seed() == s).map(x -> x.west() + "|" + x.east()).toList();
            assertThat(pairs).containsExactly("coached|baseline", "baseline|coached", "coached|dmod", "dmod|coached",
                    "baseline|dmod", "dmod|baseline");
        }
        assertThat(f.stream().map(Fixture::name).distinct()).hasSize(24);
    }

    @Test
    void withoutBothSidesTheFirstNamedTeamPlaysWest() {
        List<Fixture> f = plan(false, Shard.WHOLE, "coached", "baseline", "dmod").fixtures();
        assertThat(f).hasSize(4 * 3);
        assertThat(f.subList(0, 3)).extracting(x -> x.west() + "|" + x.east())
                .containsExactly("coached|baseline", "coached|dmod", "baseline|dmod");
        assertThat(plan(false, Shard.WHOLE, "coached", "baseline", "dmod").pairings()).hasSize(3);
        assertThat(plan(true, Shard.WHOLE, "coached", "baseline", "dmod").pairings()).hasSize(6);
    }

    @Test
    void shardsSplitTheSeedsAndTogetherPlayEveryFixtureOnce() {
        List<Fixture> whole = plan(true, Shard.WHOLE, "baseline", "dmod").fixtures();
        List<Fixture> one = plan(true, new Shard(1, 2), "baseline", "dmod").fixtures();
        List<Fixture> two = plan(true, new Shard(2, 2), "baseline", "dmod").fixtures();
        assertThat(one).extracting(Fixture::seed).containsOnly(1L, 3L);
        assertThat(two).extracting(Fixture::seed).containsOnly(2L, 4L);
        assertThat(one.size() + two.size()).isEqualTo(whole.size());
        assertThat(whole).containsAll(one).containsAll(two);
    }

    @Test
    void planSurvivesItsJsonAndRefusesTwins() {
        LeaguePlan p = plan(true, new Shard(2, 3), "coached:--pass-policy=design", "teambots:smasteams.FastBreak",
                "dmod");
        assertThat(LeaguePlan.fromJson(p.toJson())).isEqualTo(p);
        assertThat(p.teams()).extracting(LeagueTeam::label)
                .containsExactly("coached --pass-policy=design", "teambots:smasteams.FastBreak", "dmod");
        assertThatThrownBy(() -> plan(true, Shard.WHOLE, "dmod", "dmod")).hasMessageContaining("named twice");
        assertThatThrownBy(() -> plan(true, Shard.WHOLE, "dmod")).hasMessageContaining("at least two");
        assertThatThrownBy(() -> LeagueTeam.parse("teambots:", new TeamOptions())).hasMessageContaining("teambots:CLASS");
    }
}
