package org.smas.sim.series;

import java.util.ArrayList;
import java.util.List;
import org.smas.sim.play.Match;
import org.smas.sim.play.MatchSetup;
import org.smas.sim.play.Pilot;
import org.smas.sim.play.Roster;
import org.smas.report.SituationResult;
import org.smas.sim.stats.PassTracker;

/**
 * Arranged situations played one after another by one engine, so one set of processes serves them all. Each
 * situation is a match of its own (fresh world, referee, built-in players and pass tracker, its own seed) that
 * starts arranged and ends when its pass has ended, when no pass is under way after its kick window, or at the
 * match length. The engine shows the next arrangement in a few waiting frames between them: a coach and robots
 * take a game that goes back to waiting as a new one and start their game state over. Match thread only.
 */
public final class SituationSeries {
    /** Frozen robots keep the stop command their arrangement gave them. */
    private static final Pilot FROZEN = frame -> null;

    private final List<Situation> situations;
    private final List<SituationResult> results = new ArrayList<>();
    private int current = -1;

    public SituationSeries(List<Situation> situations) {
        if (situations.isEmpty()) {
            throw new IllegalArgumentException("a series needs at least one situation");
        }
        this.situations = List.copyOf(situations);
    }

    public int size() {
        return situations.size();
    }

    /** Whether a situation follows the current one. */
    public boolean hasNext() {
        return current + 1 < situations.size();
    }

    /** The next situation's match, arranged and not yet played; its robots are piloted by {@code roster}. */
    public Match next(MatchSetup base, Roster roster) {
        Situation s = situations.get(++current);
        MatchSetup setup = new MatchSetup(s.seed(), base.minutes(), base.tickMs(), base.west(), base.east(),
                base.lockstep());
        Match m = new Match(setup, id -> {
            Pilot own = roster.apply(id); // a remote robot's relay exists only once its pilot is made
            return s.frozen().contains(id) ? FROZEN : own;
        });
        m.arrange(s::arrange);
        return m;
    }

    /** Why the current situation is over after the tick just played, or {@code null} while it goes on. */
    public SituationEnd end(Match m, PassTracker passes) {
        Situation s = situations.get(current);
        if (!passes.passes().isEmpty()) {
            return SituationEnd.PASS_ENDED;
        }
        if (!passes.open() && m.tick() >= Math.round(s.kickWithinSeconds() * 1000 / m.setup().tickMs())) {
            return SituationEnd.NOT_KICKED;
        }
        return m.finished() ? SituationEnd.TIME_LIMIT : null;
    }

    /** Ends the current situation if it is over (see {@link #end}) and notes how it went; returns whether it did. */
    public boolean endIfOver(Match m, PassTracker passes) {
        SituationEnd end = end(m, passes);
        if (end == null) {
            return false;
        }
        record(m, passes, end);
        return true;
    }

    /** Notes how the current situation went. */
    public void record(Match m, PassTracker passes, SituationEnd end) {
        Situation s = situations.get(current);
        results.add(new SituationResult(s.number(), s.seed(), m.tick(), end.label(), passes.records()));
    }

    /** One entry per situation played, in order: number, seed, ticks, end and the passes the tracker closed. */
    public List<SituationResult> results() {
        return List.copyOf(results);
    }
}
