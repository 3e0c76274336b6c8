package org.smas.match.league;

import java.nio.file.Path;
import java.util.Set;
import java.util.concurrent.atomic.AtomicInteger;

/**
 * Plays no match: a score made up from the seed and the teams (stronger teams, by a digit in their name or
 * their place, score more), refuses one named pair, and fails on the seeds it is told to. Counts its calls.
 */
final class FakeMatches implements LeagueMatches {
    final AtomicInteger calls = new AtomicInteger();
    private final Set<Long> failing;
    private final String refusedEast;

    FakeMatches(String refusedEast, Long... failing) {
        this.refusedEast = refusedEast;
        this.failing = Set.of(failing);
    }

    @Override
    public void check(Fixture f) {
        if (f.east().label().equals(refusedEast)) {
            throw new IllegalArgumentException(f.pair() + ": cannot play east yet");
        }
    }

    @Override
    public MatchOutcome play(Fixture f, Path logDir) throws Exception {
        calls.incrementAndGet();
        if (failing.contains(f.seed())) {
            throw new org.smas.match.launch.MatchFailure("inproc", "the match stopped at tick 7");
        }
        int w = goals(f.seed(), f.west().label(), 0);
        int e = goals(f.seed(), f.east().label(), 1);
        boolean coachedWest = f.west().kind().equals("coached");
        return new MatchOutcome(w, e, 1200 + f.seed(), coachedWest ? new MatchOutcome.Passes(5 + f.seed() % 3, 4)
                : MatchOutcome.Passes.NONE, MatchOutcome.Passes.NONE);
    }

    private static int goals(long seed, String team, int side) {
        int strength = switch (team) {
            case "coached" -> 4;
            case "baseline" -> 2;
            default -> 1;
        };
        return (int) ((seed * 31 + team.length() * 7 + side * 3) % (strength + 2));
    }
}
