package org.smas.rcs.behaviour;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

/** Both styles play real soccer on the practice pitch: both teams score, the ball gets kicked. */
class PracticeMatchTest {

    private static int[] play(TeamStyle west, TeamStyle east) {
        int w = 0;
        int e = 0;
        int kicks = 0;
        for (long seed = 1; seed <= 3; seed++) {
            PracticePitch pitch = new PracticePitch(west, east, seed);
            pitch.play(180);
            w += pitch.west;
            e += pitch.east;
            kicks += pitch.kicks;
        }
        return new int[] {w, e, kicks};
    }

    @Test
    void baselineAgainstDmodIsAGame() {
        int[] r = play(TeamStyle.SMAS, TeamStyle.DMOD);
        assertThat(r[0]).as("west goals").isPositive();
        assertThat(r[1]).as("east goals").isPositive();
        assertThat(r[2]).as("kicks").isGreaterThan(30);
    }

    @Test
    void dmodAgainstItselfIsAGame() {
        int[] r = play(TeamStyle.DMOD, TeamStyle.DMOD);
        assertThat(r[0] + r[1]).as("goals").isGreaterThan(2);
    }

    @Test
    void sameSeedSameMatch() {
        PracticePitch a = new PracticePitch(TeamStyle.SMAS, TeamStyle.DMOD, 42);
        PracticePitch b = new PracticePitch(TeamStyle.SMAS, TeamStyle.DMOD, 42);
        a.play(60);
        b.play(60);
        assertThat(a.frame()).isEqualTo(b.frame());
    }
}
