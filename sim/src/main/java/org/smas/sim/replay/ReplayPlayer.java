package org.smas.sim.replay;

import java.util.List;

/**
 * Where a replay stands and how it moves: a position in simulated time (shown as the tick it falls in, 0 to the
 * last tick held), playing or paused, a
 * {@link ReplaySpeed}. Time passes only when told: {@link #advance(double)} moves the position by the wall
 * seconds given times the speed, so a view drives it from a timer and a test drives it by hand. Not thread-safe
 * (a view uses it on its Swing thread).
 */
public final class ReplayPlayer {
    /** How far Shift+←/→ skips. */
    public static final double SKIP_SECONDS = 5;
    /** A jump to a goal lands this long before it, to watch it happen. */
    public static final double GOAL_LEAD_SECONDS = 3;

    private final long lastTick;
    private final int tickMs;
    private final long[] goalTicks;
    /** Simulated microseconds from kick-off: whole numbers, so short timer steps add up exactly. */
    private long micros;
    private boolean playing;
    private ReplaySpeed speed = ReplaySpeed.NORMAL;

    /**
     * @param lastTick  the last tick (ticks run from 0)
     * @param tickMs    simulated milliseconds per tick
     * @param goalTicks the ticks of the goals, ascending (for jumping from goal to goal)
     */
    public ReplayPlayer(long lastTick, int tickMs, long[] goalTicks) {
        if (lastTick < 0) {
            throw new IllegalArgumentException("last tick must be >= 0, got " + lastTick);
        }
        if (tickMs < 1) {
            throw new IllegalArgumentException("tick must be >= 1 ms, got " + tickMs);
        }
        this.lastTick = lastTick;
        this.tickMs = tickMs;
        this.goalTicks = goalTicks.clone();
    }

    /** A player over a whole recorded match. */
    public static ReplayPlayer of(RecordedMatch match) {
        List<org.smas.sim.play.Goal> goals = match.goals();
        long[] ticks = new long[goals.size()];
        for (int i = 0; i < ticks.length; i++) {
            ticks[i] = goals.get(i).tick();
        }
        return new ReplayPlayer(match.lastTick(), match.tickMs(), ticks);
    }

    // ---- state ----

    /** The tick shown. */
    public long tick() {
        return micros / tickMicros();
    }

    public long lastTick() {
        return lastTick;
    }

    public boolean playing() {
        return playing;
    }

    public boolean atEnd() {
        return tick() >= lastTick;
    }

    public ReplaySpeed speed() {
        return speed;
    }

    /** Simulated seconds at the tick shown. */
    public double seconds() {
        return tick() * tickMs / 1000.0;
    }

    // ---- time ----

    /**
     * Lets {@code wallSeconds} pass: while playing, the position moves by that times the speed (in simulated
     * time); at the last tick it stops and pauses. Returns the ticks moved.
     */
    public long advance(double wallSeconds) {
        if (!(wallSeconds >= 0) || Double.isInfinite(wallSeconds)) {
            throw new IllegalArgumentException("elapsed time must be a finite number >= 0, got " + wallSeconds);
        }
        if (!playing) {
            return 0;
        }
        long before = tick();
        micros += Math.round(wallSeconds * speed.factor() * 1e6);
        if (micros >= lastTick * tickMicros()) {
            micros = lastTick * tickMicros();
            playing = false;
        }
        return tick() - before;
    }

    // ---- commands ----

    /** Plays from here; from the start when at the end. */
    public void play() {
        if (atEnd()) {
            micros = 0;
        }
        playing = lastTick > 0;
    }

    public void pause() {
        playing = false;
    }

    public void togglePlay() {
        if (playing) {
            pause();
        } else {
            play();
        }
    }

    /** Pauses and moves by {@code ticks} (negative: back), within the match. */
    public void step(long ticks) {
        playing = false;
        moveTo(tick() + ticks);
    }

    /** Moves to a tick (clamped to the match), playing on when it played. */
    public void seek(long tick) {
        moveTo(tick);
    }

    /** Moves by simulated seconds (negative: back), playing on when it played. */
    public void skip(double seconds) {
        moveTo(tick() + Math.round(seconds * 1000 / tickMs));
    }

    public void toStart() {
        moveTo(0);
    }

    /** To the last tick; pauses. */
    public void toEnd() {
        moveTo(lastTick);
        playing = false;
    }

    /**
     * To {@link #GOAL_LEAD_SECONDS} before the next goal after the tick shown; returns whether there was one.
     */
    public boolean nextGoal() {
        long now = tick();
        for (long g : goalTicks) {
            long at = leadIn(g);
            if (at > now) {
                moveTo(at);
                return true;
            }
        }
        return false;
    }

    /** To {@link #GOAL_LEAD_SECONDS} before the goal before; returns whether there was one. */
    public boolean previousGoal() {
        long now = tick();
        for (int i = goalTicks.length - 1; i >= 0; i--) {
            long at = leadIn(goalTicks[i]);
            if (at < now) {
                moveTo(at);
                return true;
            }
        }
        return false;
    }

    private long leadIn(long goalTick) {
        return Math.max(0, goalTick - Math.round(GOAL_LEAD_SECONDS * 1000 / tickMs));
    }

    public void setSpeed(ReplaySpeed s) {
        if (s == null) {
            throw new IllegalArgumentException("speed must not be null");
        }
        speed = s;
    }

    /** One speed up; returns whether it changed. */
    public boolean faster() {
        ReplaySpeed s = speed.faster();
        boolean changed = s != speed;
        speed = s;
        return changed;
    }

    /** One speed down; returns whether it changed. */
    public boolean slower() {
        ReplaySpeed s = speed.slower();
        boolean changed = s != speed;
        speed = s;
        return changed;
    }

    private void moveTo(long tick) {
        long t = Math.max(0, Math.min(lastTick, tick));
        micros = t * tickMicros();
        if (t >= lastTick) {
            playing = false;
        }
    }

    private long tickMicros() {
        return tickMs * 1000L;
    }
}
