package org.smas.sim.stats;

import java.time.Duration;
import java.util.Locale;
import java.util.function.Consumer;
import java.util.function.LongSupplier;
import org.smas.protocol.GameState;
import org.smas.report.MatchStatus;
import org.smas.report.PassCounts;
import org.smas.report.Score;
import org.smas.sim.MatchEngine;
import org.smas.sim.MatchListener;
import org.smas.sim.WorldSnapshot;

/**
 * Hands the match's status to a watcher at most once per period of wall time, and once more at the end. It only
 * reads the engine's snapshots and pass counts (on the match thread), so the match is the same with or without.
 */
public final class StatusFeed implements MatchListener {
    private final MatchEngine engine;
    private final long periodNanos;
    private final LongSupplier clock;
    private final Consumer<MatchStatus> watcher;
    private long next;
    private boolean started;

    StatusFeed(MatchEngine engine, Duration period, LongSupplier clock, Consumer<MatchStatus> watcher) {
        this.engine = engine;
        this.periodNanos = period.toNanos();
        this.clock = clock;
        this.watcher = watcher;
    }

    /** Listens to {@code engine} and hands its status to {@code watcher} every {@code period} of wall time. */
    public static StatusFeed attach(MatchEngine engine, Duration period, Consumer<MatchStatus> watcher) {
        StatusFeed feed = new StatusFeed(engine, period, System::nanoTime, watcher);
        engine.addListener(feed);
        return feed;
    }

    @Override
    public void afterTick(WorldSnapshot s) {
        long now = clock.getAsLong();
        boolean last = s.time().state() == GameState.ENDED;
        if (!last && started && now - next < 0) {
            return;
        }
        started = true;
        next = now + periodNanos;
        PassCounts p = engine.passes().counts();
        watcher.accept(new MatchStatus(s.time().state().name().toLowerCase(Locale.ROOT), s.time().tick(), s.time().totalTicks(),
                s.time().tickMs(), new Score(s.score().west(), s.score().east()), p.started(), p.completed()));
    }
}
