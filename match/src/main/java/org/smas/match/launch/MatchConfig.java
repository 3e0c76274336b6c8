package org.smas.match.launch;

import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.function.Consumer;

/**
 * Everything one local match needs.
 *
 * @param west         who plays west: {@code remote} (coach + five RCS processes), {@code baseline} (our
 *                     behaviours inside the simulator, uncoached) or {@code dmod}
 * @param basePort     coach port; vision and action ports follow (+1, +2). 0 picks free ports
 * @param logDir       per-process logs, the simulator's own summary and the coach's statistics
 * @param matchTimeout the whole match must end within this, else every process is stopped; null = none
 * @param lockstepTimeoutMs simulator: longest lockstep wait for the robots' answers; null = its default
 * @param failsafeMs   simulator: a robot whose actions stopped this long is stopped; null = its default
 * @param answerTimeoutMs RCS: longest lockstep wait for the coach's answer to a frame; null = its default
 * @param faults       network faults injected into frames, actions and instructions ({@code FaultSpec} text);
 *                     null = none
 * @param faultsSeed   seed of the injected faults (each process derives its own stream from it)
 * @param coachArgs    extra options for the coach, as on {@code smas coach}'s command line (e.g.
 *                     {@code --pass-policy design}); checked before anything starts
 * @param situations   the simulator plays these arranged situations one after another instead of a match
 *                     ({@code smas sim --scenarios FILE}; each lasts at most {@code minutes}); null = a match
 */
public record MatchConfig(long seed, double minutes, String clock, String mode, String west, String opponent,
                          Path record, Path summary, int basePort, Path logDir, boolean headless, boolean echo,
                          List<String> javaOpts, List<String> rcsJavaOpts, Duration matchTimeout,
                          Integer lockstepTimeoutMs, Integer failsafeMs, Integer answerTimeoutMs, Path fclDir,
                          String faults, long faultsSeed, List<String> coachArgs, Path situations) {

    public static final int ROBOTS = 5;
    /** The teams a side can field. */
    public static final List<String> TEAMS = List.of("remote", "baseline", "dmod");

    public MatchConfig {
        javaOpts = List.copyOf(javaOpts);
        rcsJavaOpts = List.copyOf(rcsJavaOpts);
        coachArgs = List.copyOf(coachArgs);
        if (!clock.equals("realtime") && !clock.equals("lockstep")) {
            throw new IllegalArgumentException("clock must be realtime or lockstep, not " + clock);
        }
        if (!mode.equals("synchronized") && !mode.equals("sequential")) {
            throw new IllegalArgumentException("mode must be synchronized or sequential, not " + mode);
        }
        if (!TEAMS.contains(west)) {
            throw new IllegalArgumentException("west must be remote, baseline or dmod, not " + west);
        }
        if (!List.of("baseline", "dmod").contains(opponent)) {
            throw new IllegalArgumentException("east must be baseline or dmod, not " + opponent);
        }
        if (!(minutes > 0)) {
            throw new IllegalArgumentException("minutes must be positive");
        }
    }

    /**
     * A lockstep wait for the robots' answers this long only ends when a process hangs; shorter waits (the
     * simulator's default is 100 ms) would let a slow moment of the machine change the match.
     */
    public static final int DETERMINISTIC_LOCKSTEP_TIMEOUT_MS = 20_000;
    /** Likewise the simulator's wall-clock failsafe that stops a robot whose actions stopped coming. */
    public static final int DETERMINISTIC_FAILSAFE_MS = 60_000;
    /** Likewise a robot's wait for the coach's answer to a frame (the RCS's default is 200 ms). */
    public static final int DETERMINISTIC_ANSWER_TIMEOUT_MS = 20_000;

    /**
     * A headless, deterministic lockstep match with free ports and no echo: the tests' and the experiments'
     * starting point. Nothing in it depends on how fast the processes run.
     */
    public static MatchConfig lockstep(long seed, double minutes, Path logDir) {
        Builder b = new Builder();
        b.seed = seed;
        b.minutes = minutes;
        b.logDir = logDir;
        return b.build();
    }

    /** Real time needs the match length plus start-up; lockstep is far faster but gets the same bound. */
    public static Duration defaultTimeout(String clock, double minutes) {
        return Duration.ofSeconds(Math.round(minutes * 60 * (clock.equals("realtime") ? 1.0 : 0.5)) + 90);
    }

    /** This configuration with the changes {@code edit} makes to a copy of its fields. */
    public MatchConfig with(Consumer<Builder> edit) {
        Builder b = new Builder(this);
        edit.accept(b);
        return b.build();
    }

    public MatchConfig withFaults(String spec, long seed) {
        return with(b -> {
            b.faults = spec;
            b.faultsSeed = seed;
        });
    }

    public boolean remoteWest() {
        return west.equals("remote");
    }

    public MatchConfig withSeed(long s) {
        return with(b -> b.seed = s);
    }

    public MatchConfig withLogDir(Path dir) {
        return with(b -> b.logDir = dir);
    }

    public MatchConfig withRecord(Path file) {
        return with(b -> b.record = file);
    }

    public MatchConfig withWest(String w) {
        return with(b -> b.west = w);
    }

    /** Real time takes the simulator's own lockstep and failsafe settings. */
    public MatchConfig withClockAndMode(String c, String m) {
        boolean rt = c.equals("realtime");
        return with(b -> {
            b.clock = c;
            b.mode = m;
            b.matchTimeout = defaultTimeout(c, minutes);
            if (rt) {
                b.lockstepTimeoutMs = null;
                b.failsafeMs = null;
                b.answerTimeoutMs = null;
            }
        });
    }

    public MatchConfig withMinutes(double min) {
        return with(b -> {
            b.minutes = min;
            b.matchTimeout = defaultTimeout(clock, min);
        });
    }

    /**
     * The fields of a configuration, to change before {@link #build()}. A new builder holds the defaults of
     * {@link #lockstep}: a headless, deterministic lockstep match of the coached team against DMod.
     */
    public static final class Builder {
        public long seed = 1;
        public double minutes = 5;
        public String clock = "lockstep";
        public String mode = "synchronized";
        public String west = "remote";
        public String opponent = "dmod";
        public Path record;
        public Path summary;
        public int basePort;
        public Path logDir = Path.of("target", "smas-match");
        public boolean headless = true;
        public boolean echo;
        public List<String> javaOpts = List.of();
        public List<String> rcsJavaOpts = List.of();
        /** Null: {@link #defaultTimeout} for the clock and minutes. */
        public Duration matchTimeout;
        public Integer lockstepTimeoutMs = DETERMINISTIC_LOCKSTEP_TIMEOUT_MS;
        public Integer failsafeMs = DETERMINISTIC_FAILSAFE_MS;
        public Integer answerTimeoutMs = DETERMINISTIC_ANSWER_TIMEOUT_MS;
        public Path fclDir;
        public String faults;
        public long faultsSeed = 1;
        public List<String> coachArgs = List.of();
        public Path situations;
        private boolean timeoutSet;

        public Builder() {
        }

        Builder(MatchConfig c) {
            seed = c.seed;
            minutes = c.minutes;
            clock = c.clock;
            mode = c.mode;
            west = c.west;
            opponent = c.opponent;
            record = c.record;
            summary = c.summary;
            basePort = c.basePort;
            logDir = c.logDir;
            headless = c.headless;
            echo = c.echo;
            javaOpts = c.javaOpts;
            rcsJavaOpts = c.rcsJavaOpts;
            matchTimeout = c.matchTimeout;
            timeoutSet = true;
            lockstepTimeoutMs = c.lockstepTimeoutMs;
            failsafeMs = c.failsafeMs;
            answerTimeoutMs = c.answerTimeoutMs;
            fclDir = c.fclDir;
            faults = c.faults;
            faultsSeed = c.faultsSeed;
            coachArgs = c.coachArgs;
            situations = c.situations;
        }

        /** No time-out at all (a match watched in the control panel). */
        public Builder noTimeout() {
            matchTimeout = null;
            timeoutSet = true;
            return this;
        }

        public MatchConfig build() {
            Duration t = matchTimeout != null || timeoutSet ? matchTimeout : defaultTimeout(clock, minutes);
            return new MatchConfig(seed, minutes, clock, mode, west, opponent, record, summary, basePort, logDir,
                    headless, echo, javaOpts, rcsJavaOpts, t, lockstepTimeoutMs, failsafeMs, answerTimeoutMs, fclDir,
                    faults, faultsSeed, coachArgs, situations);
        }
    }
}
