package org.smas.match.league;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.smas.match.MatchEngineKind;
import org.smas.match.tournament.SeedRange;
import org.smas.match.tournament.Shard;

class LeagueTargetsTest {
    private final LeaguePlan plan = new LeaguePlan(LeaguePlanTest.teams("coached", "baseline", "dmod"),
            new SeedRange(1, 10), 1, true, Shard.WHOLE, MatchEngineKind.INPROC);

    /** Made-up scores: coached beats everyone 3-0, baseline beats dmod 1-0 on odd seeds and draws on even ones. */
    private List<Played> played(int coachedGoals) {
        List<Played> out = new ArrayList<>();
        for (Fixture f : plan.fixtures()) {
            int w = goals(f, f.west(), coachedGoals);
            int e = goals(f, f.east(), coachedGoals);
            out.add(new Played(f, new MatchOutcome(w, e, 10, MatchOutcome.Passes.NONE, MatchOutcome.Passes.NONE)));
        }
        return out;
    }

    private static int goals(Fixture f, LeagueTeam t, int coachedGoals) {
        return switch (t.label()) {
            case "coached" -> coachedGoals;
            case "baseline" -> f.seed() % 2 == 1 && !f.west().label().equals("coached")
                    && !f.east().label().equals("coached") ? 1 : 0;
            default -> 0;
        };
    }

    private List<LeagueTargets.Verdict> judge(List<Played> p) {
        return LeagueTargets.judge(plan, p, Standings.of(plan.teams(), p, BradleyTerry.rate(plan.teams(), p)));
    }

    @Test
    void aCoachedTeamThatWinsEverythingMeetsEveryTarget() {
        List<LeagueTargets.Verdict> v = judge(played(3));
        assertThat(v).extracting(LeagueTargets.Verdict::verdict).containsOnly("met");
        assertThat(v).extracting(LeagueTargets.Verdict::what).anyMatch(w -> w.contains("finishes first"))
                .anyMatch(w -> w.contains("on each side"))
                .anyMatch(w -> w.contains("baseline goal difference against dmod"))
                .anyMatch(w -> w.contains("west − east goal difference against baseline"));
        assertThat(v).hasSize(5);
    }

    @Test
    void aCoachedTeamThatOnlyDrawsMissesThem() {
        List<LeagueTargets.Verdict> v = judge(played(0));
        assertThat(v.get(0).verdict()).isEqualTo("missed");
        assertThat(v.get(1).verdict()).isEqualTo("missed");
        assertThat(v.get(1).figure()).startsWith("0.0 % against");
        assertThat(v.get(2).verdict()).isEqualTo("missed");
    }

    @Test
    void noCoachedTeamNoTargets() {
        LeaguePlan p = new LeaguePlan(LeaguePlanTest.teams("baseline", "dmod"), new SeedRange(1, 2), 1, true,
                Shard.WHOLE, MatchEngineKind.INPROC);
        assertThat(LeagueTargets.judge(p, List.of(), List.of())).isEmpty();
    }
}
