package org.smas.match.launch;

import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.function.Consumer;
import java.util.function.UnaryOperator;
import org.smas.auth.SecretSource;
import org.smas.protocol.CoordinationMode;
import org.smas.protocol.Side;
import org.smas.sim.ClockMode;
import org.smas.sim.play.TeamKind;

/**
 * Everything one local match needs, in groups: the game, who plays each side, how long the processes wait,
 * the network, the outputs and how the processes run. {@link #with} and {@link Builder} make changed copies.
 *
 * @param west the west team; {@code east} the east team. Either may be a coached team (a coach and five RCSs),
 *             or both (two coaches, ten RCSs)
 */
public record MatchConfig(Game game, SideSetup west, SideSetup east, Waits waits, Network network, Outputs outputs,
                          Processes processes) {

    public static final int ROBOTS = 5;

    /**
     * What is played.
     *
     * @param fclDir     fuzzy rule files of the simulator's teams and the RCSs; null = the bundled ones
     * @param situations the simulator plays these arranged situations one after another instead of a match
     *                   ({@code smas sim --scenarios FILE}; each lasts at most {@code minutes}); null = a match
     * @param teamPath   where TeamBots sides load their classes from ({@code --team-path PATH[:PATH...]}); null =
     *                   none
     */
    public record Game(long seed, double minutes, ClockMode clock, Path fclDir, Path situations, String teamPath) {
        public Game {
            if (!(minutes > 0)) {
                throw new IllegalArgumentException("minutes must be positive");
            }
            if (clock == null) {
                throw new IllegalArgumentException("a match needs a clock");
            }
        }

        public Game(long seed, double minutes, ClockMode clock, Path fclDir, Path situations) {
            this(seed, minutes, clock, fclDir, situations, null);
        }
    }

    /**
     * How long things may take; a null wait is the process's own default.
     *
     * @param matchTimeout      the whole match must end within this, else every process is stopped; null = none
     * @param lockstepTimeoutMs simulator: longest lockstep wait for the robots' answers
     * @param failsafeMs        simulator: a robot whose actions stopped this long is stopped
     * @param answerTimeoutMs   RCS: longest lockstep wait for the coach's answer to a frame
     */
    public record Waits(Duration matchTimeout, Integer lockstepTimeoutMs, Integer failsafeMs, Integer answerTimeoutMs) {
    }

    /**
     * @param basePort   coach port; vision and action ports follow (+1, +2). 0 picks free ports
     * @param faults     network faults injected into frames, actions and instructions ({@code FaultSpec} text);
     *                   null = none
     * @param faultsSeed seed of the injected faults (each process derives its own stream from it)
     * @param secret     the team secret of the processes engine (the in-process engine has no network to guard)
     */
    public record Network(int basePort, String faults, long faultsSeed, SecretSource secret) {
        public Network {
            secret = secret == null ? SecretSource.none() : secret;
        }
    }

    /**
     * @param logDir  per-process logs, the simulator's own report and the coach's
     * @param record  the match log; null = none
     * @param summary the match summary JSON; null = none
     * @param echo    every process's output also to the console
     */
    public record Outputs(Path logDir, Path record, Path summary, boolean echo) {
    }

    /** How the processes run: with or without the control panel, and their JVM options. */
    public record Processes(boolean headless, List<String> javaOpts, List<String> rcsJavaOpts) {
        public Processes {
            javaOpts = List.copyOf(javaOpts);
            rcsJavaOpts = List.copyOf(rcsJavaOpts);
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
        return new Builder().seed(seed).minutes(minutes).logDir(logDir).build();
    }

    /** Real time needs the match length plus start-up; lockstep is far faster but gets the same bound. */
    public static Duration defaultTimeout(ClockMode clock, double minutes) {
        return Duration.ofSeconds(Math.round(minutes * 60 * (clock == ClockMode.REALTIME ? 1.0 : 0.5)) + 90);
    }

    /** This configuration with the changes {@code edit} makes to a builder holding its fields. */
    public MatchConfig with(UnaryOperator<Builder> edit) {
        return edit.apply(new Builder(this)).build();
    }

    public MatchConfig withFaults(String spec, long seed) {
        return with(b -> b.faults(spec).faultsSeed(seed));
    }

    /** Whether a coach and five RCS processes play west. */
    public boolean remoteWest() {
        return west.coached();
    }

    /**
     * The side a coach and five RCS processes play (west when both sides are coached), or {@code null} when neither
     * is.
     */
    public Side coachedSide() {
        return west.coached() ? Side.WEST : east.coached() ? Side.EAST : null;
    }

    /** The sides with a coached team: none, one, or both (west first). */
    public List<Side> coachedSides() {
        return java.util.Arrays.stream(Side.values()).filter(s -> side(s).coached()).toList();
    }

    /** The coached team's setup, or {@code null} when both sides are built-in teams. */
    public SideSetup coached() {
        Side s = coachedSide();
        return s == null ? null : side(s);
    }

    /** The sides a TeamBots team plays. */
    public java.util.List<Side> teamBotsSides() {
        java.util.List<Side> out = new java.util.ArrayList<>();
        for (Side s : Side.values()) {
            if (side(s).isTeamBots()) {
                out.add(s);
            }
        }
        return out;
    }

    /** The setup of {@code side}. */
    public SideSetup side(Side side) {
        return side == Side.WEST ? west : east;
    }

    public MatchConfig withSeed(long s) {
        return with(b -> b.seed(s));
    }

    public MatchConfig withLogDir(Path dir) {
        return with(b -> b.logDir(dir));
    }

    public MatchConfig withRecord(Path file) {
        return with(b -> b.record(file));
    }

    public MatchConfig withWest(SideSetup w) {
        return with(b -> b.west(w));
    }

    /** Real time takes the simulator's own lockstep and failsafe settings. */
    public MatchConfig withClockAndMode(ClockMode c, CoordinationMode m) {
        boolean rt = c == ClockMode.REALTIME;
        return with(b -> {
            Builder t = b.clock(c).west(b.west().withMode(m)).east(b.east().withMode(m))
                    .matchTimeout(defaultTimeout(c, game.minutes()));
            return rt ? t.lockstepTimeoutMs(null).failsafeMs(null).answerTimeoutMs(null) : t;
        });
    }

    public MatchConfig withMinutes(double min) {
        return with(b -> b.minutes(min).matchTimeout(defaultTimeout(game.clock(), min)));
    }

    /**
     * An immutable builder: every setter returns a new builder and leaves this one as it was, so a builder can be
     * shared and branched. A new builder holds the defaults of {@link #lockstep}: a headless, deterministic lockstep
     * match of the coached team against DMod. A new option is one field and one setter here, and its record.
     */
    public static final class Builder {
        private long seed = 1;
        private double minutes = 5;
        private ClockMode clock = ClockMode.LOCKSTEP;
        private SideSetup west = SideSetup.of(TeamKind.REMOTE);
        private SideSetup east = SideSetup.of(TeamKind.DMOD);
        private Path record;
        private Path summary;
        private int basePort;
        private Path logDir = Path.of("target", "smas-match");
        private boolean headless = true;
        private boolean echo;
        private List<String> javaOpts = List.of();
        private List<String> rcsJavaOpts = List.of();
        /** Null: {@link #defaultTimeout} for the clock and minutes, unless {@link #noTimeout}. */
        private Duration matchTimeout;
        private Integer lockstepTimeoutMs = DETERMINISTIC_LOCKSTEP_TIMEOUT_MS;
        private Integer failsafeMs = DETERMINISTIC_FAILSAFE_MS;
        private Integer answerTimeoutMs = DETERMINISTIC_ANSWER_TIMEOUT_MS;
        private Path fclDir;
        private String faults;
        private long faultsSeed = 1;
        private SecretSource secret = SecretSource.none();
        private Path situations;
        private String teamPath;
        private boolean timeoutSet;

        public Builder() {
        }

        private Builder(Builder o) {
            seed = o.seed;
            minutes = o.minutes;
            clock = o.clock;
            west = o.west;
            east = o.east;
            record = o.record;
            summary = o.summary;
            basePort = o.basePort;
            logDir = o.logDir;
            headless = o.headless;
            echo = o.echo;
            javaOpts = o.javaOpts;
            rcsJavaOpts = o.rcsJavaOpts;
            matchTimeout = o.matchTimeout;
            lockstepTimeoutMs = o.lockstepTimeoutMs;
            failsafeMs = o.failsafeMs;
            answerTimeoutMs = o.answerTimeoutMs;
            fclDir = o.fclDir;
            faults = o.faults;
            faultsSeed = o.faultsSeed;
            secret = o.secret;
            situations = o.situations;
            teamPath = o.teamPath;
            timeoutSet = o.timeoutSet;
        }

        private Builder(MatchConfig c) {
            seed = c.game.seed();
            minutes = c.game.minutes();
            clock = c.game.clock();
            fclDir = c.game.fclDir();
            situations = c.game.situations();
            teamPath = c.game.teamPath();
            west = c.west;
            east = c.east;
            matchTimeout = c.waits.matchTimeout();
            timeoutSet = true;
            lockstepTimeoutMs = c.waits.lockstepTimeoutMs();
            failsafeMs = c.waits.failsafeMs();
            answerTimeoutMs = c.waits.answerTimeoutMs();
            basePort = c.network.basePort();
            faults = c.network.faults();
            faultsSeed = c.network.faultsSeed();
            secret = c.network.secret();
            logDir = c.outputs.logDir();
            record = c.outputs.record();
            summary = c.outputs.summary();
            echo = c.outputs.echo();
            headless = c.processes.headless();
            javaOpts = c.processes.javaOpts();
            rcsJavaOpts = c.processes.rcsJavaOpts();
        }

        /** A copy with one change: the only place a builder's fields are written after it is made. */
        private Builder changed(Consumer<Builder> change) {
            Builder b = new Builder(this);
            change.accept(b);
            return b;
        }

        public Builder seed(long v) {
            return changed(b -> b.seed = v);
        }

        public Builder minutes(double v) {
            return changed(b -> b.minutes = v);
        }

        public Builder clock(ClockMode v) {
            return changed(b -> b.clock = v);
        }

        public Builder west(SideSetup v) {
            return changed(b -> b.west = v);
        }

        public Builder east(SideSetup v) {
            return changed(b -> b.east = v);
        }

        public Builder record(Path v) {
            return changed(b -> b.record = v);
        }

        public Builder summary(Path v) {
            return changed(b -> b.summary = v);
        }

        public Builder basePort(int v) {
            return changed(b -> b.basePort = v);
        }

        public Builder logDir(Path v) {
            return changed(b -> b.logDir = v);
        }

        public Builder headless(boolean v) {
            return changed(b -> b.headless = v);
        }

        public Builder echo(boolean v) {
            return changed(b -> b.echo = v);
        }

        public Builder javaOpts(List<String> v) {
            return changed(b -> b.javaOpts = v);
        }

        public Builder rcsJavaOpts(List<String> v) {
            return changed(b -> b.rcsJavaOpts = v);
        }

        public Builder matchTimeout(Duration v) {
            return changed(b -> b.matchTimeout = v);
        }

        public Builder lockstepTimeoutMs(Integer v) {
            return changed(b -> b.lockstepTimeoutMs = v);
        }

        public Builder failsafeMs(Integer v) {
            return changed(b -> b.failsafeMs = v);
        }

        public Builder answerTimeoutMs(Integer v) {
            return changed(b -> b.answerTimeoutMs = v);
        }

        public Builder fclDir(Path v) {
            return changed(b -> b.fclDir = v);
        }

        public Builder faults(String v) {
            return changed(b -> b.faults = v);
        }

        public Builder faultsSeed(long v) {
            return changed(b -> b.faultsSeed = v);
        }

        public Builder secret(SecretSource v) {
            return changed(b -> b.secret = v);
        }

        public Builder situations(Path v) {
            return changed(b -> b.situations = v);
        }

        public Builder teamPath(String v) {
            return changed(b -> b.teamPath = v);
        }

        public SideSetup west() {
            return west;
        }

        public SideSetup east() {
            return east;
        }

        public long faultsSeed() {
            return faultsSeed;
        }

        /** The coached team's coach options (whichever side it plays). */
        public Builder coachArgs(List<String> args) {
            return east.coached() ? east(east.withCoachArgs(args)) : west(west.withCoachArgs(args));
        }

        /** No time-out at all (a match watched in the control panel). */
        public Builder noTimeout() {
            return changed(b -> {
                b.matchTimeout = null;
                b.timeoutSet = true;
            });
        }

        public MatchConfig build() {
            Duration t = matchTimeout != null || timeoutSet ? matchTimeout : defaultTimeout(clock, minutes);
            return new MatchConfig(new Game(seed, minutes, clock, fclDir, situations, teamPath), west, east,
                    new Waits(t, lockstepTimeoutMs, failsafeMs, answerTimeoutMs), new Network(basePort, faults, faultsSeed, secret),
                    new Outputs(logDir, record, summary, echo), new Processes(headless, javaOpts, rcsJavaOpts));
        }
    }
}
