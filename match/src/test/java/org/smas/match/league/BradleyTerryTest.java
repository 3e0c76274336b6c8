package org.smas.match.league;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

class BradleyTerryTest {

    @Test
    void twoTeamsThreeWinsInFourAreThreeToOne() {
        double[] r = BradleyTerry.fit(new double[][]{{0, 3}, {1, 0}}, new double[][]{{0, 4}, {4, 0}});
        assertThat(r[0] - r[1]).isCloseTo(400 * Math.log10(3), within(1e-9));
        assertThat((r[0] + r[1]) / 2).isCloseTo(1500, within(1e-9));
    }

    /**
     * By hand: with strengths 4 : 2 : 1, A–B over 6 matches expects A 4 wins, B–C over 6 expects B 4, A–C over 10
     * expects A 8. Those counts satisfy the MM fixpoint W_i = Σ_j n_ij p_i / (p_i + p_j) exactly (A: 4 + 8 = 12,
     * B: 2 + 4 = 6, C: 2 + 2 = 4), so the fit is 4 : 2 : 1, geometric mean 2: ratings 1500 ± 400 log₁₀ 2.
     */
    @Test
    void threeTeamsMeetTheHandComputedFixpoint() {
        double[][] wins = {{0, 4, 8}, {2, 0, 4}, {2, 2, 0}};
        double[][] games = {{0, 6, 10}, {6, 0, 6}, {10, 6, 0}};
        double[] r = BradleyTerry.fit(wins, games);
        assertThat(r[0]).isCloseTo(1500 + 400 * Math.log10(2), within(1e-6));
        assertThat(r[1]).isCloseTo(1500, within(1e-6));
        assertThat(r[2]).isCloseTo(1500 - 400 * Math.log10(2), within(1e-6));
    }

    @Test
    void aTeamWithoutAMatchHasNoRating() {
        double[] r = BradleyTerry.fit(new double[][]{{0, 1, 0}, {1, 0, 0}, {0, 0, 0}},
                new double[][]{{0, 2, 0}, {2, 0, 0}, {0, 0, 0}});
        assertThat(r[0]).isCloseTo(1500, within(1e-9));
        assertThat(r[2]).isNaN();
    }

    private static List<Played> league(List<LeagueTeam> t, int seeds) {
        List<Played> played = new ArrayList<>();
        for (long s = 1; s <= seeds; s++) {
            // the first team wins every match: only the prior keeps its rating finite
            played.add(match(s, t.get(0), t.get(1), 2, 0));
            played.add(match(s, t.get(1), t.get(2), (int) (s % 3), (int) (s % 2)));
            played.add(match(s, t.get(2), t.get(0), 0, 1));
        }
        return played;
    }

    private static Played match(long seed, LeagueTeam w, LeagueTeam e, int gw, int ge) {
        return new Played(new Fixture(seed, w, e, 1), new MatchOutcome(gw, ge, 10, MatchOutcome.Passes.NONE,
                MatchOutcome.Passes.NONE));
    }

    @Test
    void ratingsAreFiniteOrderedAndTheBootstrapIsReproducible() {
        List<LeagueTeam> t = LeaguePlanTest.teams("coached", "baseline", "dmod");
        List<Played> played = league(t, 12);
        BradleyTerry.Ratings a = BradleyTerry.rate(t, played);
        BradleyTerry.Ratings b = BradleyTerry.rate(t, played);
        assertThat(a.rating()).containsExactly(b.rating());
        assertThat(a.ci()).isEqualTo(b.ci());
        assertThat(a.rating()[0]).isFinite().isGreaterThan(a.rating()[1]).isGreaterThan(a.rating()[2]);
        assertThat(a.rating()[0] + a.rating()[1] + a.rating()[2]).isCloseTo(4500, within(1e-6));
        for (int i = 0; i < 3; i++) {
            assertThat(a.ci().get(i).low()).isLessThanOrEqualTo(a.rating()[i]);
            assertThat(a.ci().get(i).high()).isGreaterThanOrEqualTo(a.rating()[i]);
        }
        // the same matches in another order: the same ratings
        List<Played> shuffled = new ArrayList<>(played);
        java.util.Collections.reverse(shuffled);
        assertThat(BradleyTerry.rate(t, shuffled).rating()).containsExactly(a.rating());
        assertThat(BradleyTerry.rate(t, shuffled).ci()).isEqualTo(a.ci());
    }
}
