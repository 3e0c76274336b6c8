package org.smas.sim;

import org.smas.report.Score;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;
import java.util.concurrent.atomic.AtomicReference;
import java.util.concurrent.locks.LockSupport;
import org.slf4j.Logger;
import org.slf4j.LoggerFactory;
import org.smas.protocol.CoachInstruction;
import org.smas.protocol.GameState;
import org.smas.protocol.GameStateChange;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.VisionFrame;
import org.smas.sim.play.FrameBuilder;
import org.smas.sim.play.Goal;
import org.smas.sim.play.Match;
import org.smas.sim.play.MatchSetup;
import org.smas.sim.play.RelayedPilot;
import org.smas.sim.play.Roster;
import org.smas.sim.net.ActionIntake;
import org.smas.sim.net.FramePublisher;
import org.smas.sim.net.FrameTimes;
import org.smas.sim.net.InstructionIntake;
import org.smas.sim.plan.TeamPlans;
import org.smas.protocol.Side;
import org.smas.sim.record.MatchRecorder;
import org.smas.sim.series.SituationSeries;
import org.smas.sim.stats.LatencyStats;
import org.smas.sim.stats.PassTracker;
import org.smas.sim.world.Referee;
import org.smas.sim.world.World;

/**
 * The simulator's model at run time: plays a {@link Match} tick by tick on its own match thread, paced by the
 * {@link ClockMode}, publishing every frame, applying remote robots' actions from the {@link ActionIntake},
 * recording and counting. No window code: views read {@link #snapshot()} or listen, and drive the game with
 * {@link #start()}, {@link #pause()}, {@link #resume()} and {@link #end()} (thread-safe, from any thread).
 *
 * <p>Game states: waiting → running → paused ↔ running → ended. While waiting or paused the current frame is
 * still broadcast at the frame rate (with its game state) so robots see the world; the world does not move.
 */
public final class MatchEngine implements AutoCloseable {
    private static final Logger LOG = LoggerFactory.getLogger(MatchEngine.class);
    /** How often the engine asks the vision system who subscribed. */
    private static final int SUBSCRIBER_REFRESH_TICKS = 20;
    /** Pass time limit (decided): a kicked pass must reach a robot within this many seconds. */
    private static final double PASS_LIMIT_SECONDS = 5;
    /** Waiting frames that show a series' next arrangement before it runs (two: robots see it at rest). */
    private static final int SETUP_FRAMES = 2;

    private final EngineSettings settings;
    private final MatchSetup setup;
    private final Roster roster;
    /** Replaced between the situations of a series, else the one match. */
    private volatile Match match;
    private final int[] remoteIds;
    private final FrameTimes frameTimes = new FrameTimes();
    private final LatencyStats latency = new LatencyStats();
    private final ActionIntake intake;
    /** Robot id → the receiver its applied kick passes to (0: none), for the record's pass labels. */
    private final java.util.function.IntUnaryOperator passLabels;
    private volatile PassTracker passes;
    /** Each side's coach's copies (two coached teams each have their own), drained west first. */
    private final InstructionIntake westCopies;
    private final InstructionIntake eastCopies;
    private final TeamPlans plan = new TeamPlans();
    /** The copies that go on the record with the tick being played (match thread). */
    private final List<CoachInstruction> recordedCopies = new ArrayList<>();
    /** The tick the copies being taken belong to, and the one sink that takes them (no lambda per tick). */
    private long copyTick;
    private final InstructionIntake.Sink takeWestCopy = (c, frameTick) -> takeCopy(Side.WEST, c, frameTick);
    private final InstructionIntake.Sink takeEastCopy = (c, frameTick) -> takeCopy(Side.EAST, c, frameTick);
    private final MatchListeners listeners = new MatchListeners();
    private final AtomicReference<GameState> state = new AtomicReference<>(GameState.WAITING);
    private final CountDownLatch ended = new CountDownLatch(1);
    private final MatchCounters counters = new MatchCounters();
    private final TickPacer pacer;
    private final boolean lockstep;
    /** Lockstep ticks played by the thread of the last answer, once {@link #tickOnLastAnswer} is called. */
    private final AnswerDrivenTicks answerTicks;
    private volatile boolean tickOnLastAnswer;

    private volatile FramePublisher vision = FramePublisher.NONE;
    private volatile MatchRecorder recorder;
    private volatile WorldSnapshot snapshot;
    private volatile Thread matchThread;
    private volatile long wallNanos;

    /** Tag of the last frame sent: written by the match thread, read by the answers' thread too. */
    private volatile long frameTag;
    // match thread only
    private Set<Integer> subscribed = Set.of();
    private final KickOffWarmUp warmUp = new KickOffWarmUp();
    private GameState announcedState;
    private SituationSeries series;

    public MatchEngine(EngineSettings settings, Roster roster) {
        this.settings = settings;
        this.setup = settings.setup();
        this.roster = roster;
        this.match = new Match(setup, roster);
        List<Integer> remote = new ArrayList<>();
        for (int id = ObjectIds.WEST_FIRST; id <= ObjectIds.EAST_LAST; id++) {
            // relayed from outside the simulator (a roster may pilot a remote side itself: a TeamBots team)
            if (setup.isRemote(id) && roster.relayed(id) != null) {
                remote.add(id);
            }
        }
        this.remoteIds = remote.stream().mapToInt(Integer::intValue).toArray();
        this.intake = new ActionIntake(setup::isRemote, settings.failsafeMillis(), System::nanoTime, frameTimes,
                latency);
        this.intake.onAction(this::answerArrived);
        this.passLabels = intake::passTo;
        this.westCopies = new InstructionIntake(frameTimes);
        this.eastCopies = new InstructionIntake(frameTimes);
        this.westCopies.onCopy(this::answerArrived);
        this.eastCopies.onCopy(this::answerArrived);
        this.passes = newPassTracker();
        this.pacer = new TickPacer(settings, remoteIds.length > 0, state::get, this::allAnswered, counters);
        this.lockstep = settings.clock() == ClockMode.LOCKSTEP;
        this.answerTicks = new AnswerDrivenTicks(this::allAnswered, () -> state.get() == GameState.RUNNING,
                settings.lockstepTimeoutMs() * 1_000_000L, counters);
        this.snapshot = buildSnapshot(GameState.WAITING);
    }

    // ---- wiring (before running) ----

    /** Where frames go (default: nowhere). */
    public void publishTo(FramePublisher publisher) {
        this.vision = publisher;
    }

    /**
     * In lockstep, the thread that delivers the last answer to a frame plays the next tick itself (before running).
     * For answers that come on a transport's event loop, as the action port's do: a tick then follows its last
     * answer with no hand-over to the match thread. Not for answers delivered inside a tick (in-memory links): the
     * tick would re-enter itself. A series keeps the match thread.
     */
    public void tickOnLastAnswer() {
        this.tickOnLastAnswer = true;
    }

    /** Records the match (optional). */
    public void recordTo(MatchRecorder recorder) {
        if (series != null) {
            throw new IllegalStateException("a series is not recorded: a match log holds one match");
        }
        this.recorder = recorder;
    }

    /**
     * Plays these arranged situations one after another instead of one match (before running; not with a
     * recorder: a match log holds one match).
     */
    public void playSeries(SituationSeries s) {
        if (matchThread != null || recorder != null) {
            throw new IllegalStateException("a series is set before the engine runs, and is not recorded");
        }
        this.series = s;
        this.match = s.next(setup, roster);
        this.snapshot = buildSnapshot(GameState.WAITING);
    }

    /** The series being played, or {@code null} for a match. */
    public SituationSeries series() {
        return series;
    }

    /** The intake to bind to the action port. */
    public ActionIntake intake() {
        return intake;
    }

    /** Where the copies of the west coach, or of a match's one coach, go (the action port routes them here). */
    public InstructionIntake instructions() {
        return westCopies;
    }

    /** Where the copies of {@code side}'s coach go when two coached teams meet (one coach: either will do). */
    public InstructionIntake instructions(Side side) {
        return side == Side.EAST ? eastCopies : westCopies;
    }

    public void addListener(MatchListener l) {
        listeners.add(l);
    }

    // ---- commands (any thread) ----

    /** Waiting → running. Returns whether the state changed. */
    public boolean start() {
        return change(GameState.WAITING, GameState.RUNNING);
    }

    /** Running → paused. */
    public boolean pause() {
        return change(GameState.RUNNING, GameState.PAUSED);
    }

    /** Paused → running. */
    public boolean resume() {
        return change(GameState.PAUSED, GameState.RUNNING);
    }

    /** Any state → ended (the match stops where it is; the log and summary are completed). */
    public boolean end() {
        GameState before = state.getAndSet(GameState.ENDED);
        wake();
        return before != GameState.ENDED;
    }

    private boolean change(GameState from, GameState to) {
        boolean changed = state.compareAndSet(from, to);
        if (changed) {
            wake();
        }
        return changed;
    }

    /**
     * An action or a copy came in (transport thread). Only the lockstep wait is for answers, and it wakes the match
     * thread once per tick, for the last answer to the frame, not for each: the answers of a tick all arrive on the
     * action port's one thread, so the last one sees them all.
     */
    private void answerArrived() {
        if (lockstep && allAnswered() && !answerTicks.answered()) {
            wake();
        }
    }

    private void wake() {
        Thread t = matchThread;
        if (t != null) {
            LockSupport.unpark(t);
        }
    }

    // ---- reading (any thread) ----

    /**
     * How many of a side's robots are relayed from outside the simulator (robot control systems over the network):
     * five for a remote side, none for a built-in team or a team the simulator hosts (a TeamBots team).
     */
    public int relayedRobots(org.smas.protocol.Side side) {
        int n = 0;
        for (int id : remoteIds) {
            if (ObjectIds.sideOf(id) == side) {
                n++;
            }
        }
        return n;
    }

    public GameState state() {
        return state.get();
    }

    /** The latest picture of the match (after the last tick). */
    public WorldSnapshot snapshot() {
        return snapshot;
    }

    public EngineSettings settings() {
        return settings;
    }

    /** Waits for the match to end; returns whether it did within the time. */
    public boolean awaitEnd(Duration timeout) throws InterruptedException {
        return ended.await(timeout.toNanos(), TimeUnit.NANOSECONDS);
    }

    public boolean isEnded() {
        return ended.getCount() == 0;
    }

    // ---- the match thread ----

    /** Starts the match thread. */
    public Thread launch() {
        Thread t = new Thread(this::run, "smas-match");
        t.start();
        return t;
    }

    /** Runs the match on the calling thread until it ends. */
    public void run() {
        matchThread = Thread.currentThread();
        long began = System.nanoTime();
        GameState seen = GameState.WAITING;
        try {
            long deadline = System.nanoTime();
            boolean announced = false;
            while (true) {
                GameState st = state.get();
                if (st != seen) {
                    fireStateChange(seen, st);
                    seen = st;
                }
                if (st == GameState.ENDED) {
                    break;
                }
                if (st != GameState.RUNNING) {
                    announced = false;
                    if (st == GameState.WAITING && readyToStart()) {
                        start();
                        continue;
                    }
                    takeCopies();
                    broadcast(match.frame(), st);
                    snapshot = buildSnapshot(st);
                    listeners.afterTick(snapshot);
                    deadline = pacer.sleepUntil(deadline + pacer.tickNanos(), st);
                    continue;
                }
                if (!announced && answersPlay()) {
                    // the answers play the running ticks from the first frame on; back here when the game stops
                    answerTicks.run(() -> broadcast(match.frame(), GameState.RUNNING), this::answeredTick);
                    continue;
                }
                if (!announced) {
                    // the running world's first frame: robots answer it before the first tick
                    broadcast(match.frame(), GameState.RUNNING);
                    announced = true;
                    deadline = System.nanoTime();
                    deadline = pacer.pace(deadline);
                    continue;
                }
                playTick();
                if (series != null) {
                    deadline = pacer.pace(deadline);
                    if (situationOver()) {
                        announced = false;
                    }
                    continue;
                }
                if (match.finished()) {
                    state.compareAndSet(GameState.RUNNING, GameState.ENDED);
                    continue;
                }
                deadline = pacer.pace(deadline);
            }
        } catch (RuntimeException e) {
            LOG.error("match stopped by an error at tick {}", match.tick(), e);
            state.set(GameState.ENDED);
            throw e;
        } finally {
            wallNanos = System.nanoTime() - began;
            finish(seen);
        }
    }

    private boolean answersPlay() {
        return tickOnLastAnswer && lockstep && series == null && remoteIds.length > 0;
    }

    /** A tick played for the answers: the match thread's running step; false once the match is over. */
    private boolean answeredTick() {
        playTick();
        if (match.finished()) {
            state.compareAndSet(GameState.RUNNING, GameState.ENDED);
            wake();
            return false;
        }
        return state.get() == GameState.RUNNING;
    }

    private boolean readyToStart() {
        if (!settings.autoStart()) {
            return false;
        }
        if (remoteIds.length == 0) {
            return true;
        }
        subscribed = vision.subscribedRobots();
        int n = 0;
        boolean allAnswered = true;
        for (int id : remoteIds) {
            if (subscribed.contains(id)) {
                n++;
                allAnswered &= intake.hasAnswered(id, frameTag);
            }
        }
        if (n < Math.min(settings.startWhen(), remoteIds.length)) {
            warmUp.restart();
            return false;
        }
        // nobody subscribed (--start-when 0) has nothing to warm up
        return lockstep || n == 0 || warmUp.ready(allAnswered);
    }

    private void playTick() {
        for (int id : remoteIds) {
            if (!intake.hasAnswered(id, frameTag)) {
                counters.lateOrMissingAnswer();
            }
            RelayedPilot relay = roster.relayed(id);
            relay.set(intake.next(id, relay.current()));
            relay.show(intake.displayString(id));
        }
        match.decide();
        takeCopies();
        MatchRecorder rec = recorder;
        if (rec != null) {
            rec.recordTick(match, recordedCopies, passLabels);
        }
        long played = match.tick();
        Referee.Call call = match.advance();
        World w = match.world();
        // a pass starts when a remote robot's kick on a pass instruction (RobotAction.passTo) hits the ball
        int kicker = w.kickedBy();
        int receiver = kicker != 0 ? intake.passTo(kicker) : 0;
        if (receiver != 0) {
            int ri = World.indexOf(receiver);
            passes.passStarted(kicker, receiver, played,
                    Math.hypot(w.robotX(ri) - w.ballX(), w.robotY(ri) - w.ballY()),
                    plan.plannedTick(kicker, receiver));
        }
        passes.onStep(played, w.touchedBy(), w.kickedBy(), call != Referee.Call.PLAY_ON, w.ballX(), w.ballY());
        if (remoteIds.length > 0 && match.tick() % SUBSCRIBER_REFRESH_TICKS == 0) {
            subscribed = vision.subscribedRobots();
        }
        GameState now = match.finished() ? GameState.ENDED : GameState.RUNNING;
        broadcast(match.frame(), now);
        WorldSnapshot s = buildSnapshot(state.get() == GameState.ENDED ? GameState.ENDED : now);
        snapshot = s;
        if (call == Referee.Call.WEST_SCORES || call == Referee.Call.EAST_SCORES) {
            Goal g = new Goal(played, call == Referee.Call.WEST_SCORES ? org.smas.protocol.Side.WEST
                    : org.smas.protocol.Side.EAST);
            listeners.goal(g, s);
        }
        listeners.afterTick(s);
    }

    /**
     * Takes the instruction copies that arrived into the plan, at the current tick; those answering a frame of the
     * running game go on the record with it (TAG: this tick, {@code IC}: the tick of the frame answered), so in
     * lockstep the copy of frame N is recorded at tick N. Copies of waiting or paused frames only update the plan;
     * empty answers (lockstep: nothing new) are not recorded.
     */
    private void takeCopies() {
        recordedCopies.clear();
        copyTick = match.tick();
        westCopies.drain(takeWestCopy);
        eastCopies.drain(takeEastCopy);
    }

    private void takeCopy(Side side, CoachInstruction c, long frameTick) {
        plan.apply(side, c, copyTick);
        if (frameTick >= 0 && !c.saysNothing()) { // an empty lockstep answer decides nothing: not worth a line
            recordedCopies.add(new CoachInstruction(copyTick, frameTick, c.team(), c.players(), c.spots()));
        }
    }

    /**
     * Ends the series' current situation when it is over: sets the next one up and shows it in waiting frames,
     * or ends the series after the last. Returns whether the situation ended.
     */
    private boolean situationOver() {
        if (!series.endIfOver(match, passes)) {
            return false;
        }
        if (!series.hasNext()) {
            state.compareAndSet(GameState.RUNNING, GameState.ENDED);
            return true;
        }
        match = series.next(setup, roster);
        passes = newPassTracker();
        long deadline = System.nanoTime();
        for (int i = 0; i < SETUP_FRAMES && state.get() == GameState.RUNNING; i++) {
            broadcast(match.frame(), GameState.WAITING);
            snapshot = buildSnapshot(GameState.WAITING);
            listeners.afterTick(snapshot);
            deadline = pacer.pace(deadline);
        }
        return true;
    }

    private PassTracker newPassTracker() {
        return new PassTracker(Math.round(PASS_LIMIT_SECONDS * 1000 / setup.tickMs()));
    }

    private boolean allAnswered() {
        if (!westCopies.answered(frameTag) || !eastCopies.answered(frameTag)) {
            return false;
        }
        for (int id : remoteIds) {
            if (!intake.hasAnswered(id, frameTag)) {
                return false;
            }
        }
        return true;
    }

    private void broadcast(VisionFrame frame, GameState st) {
        long tag = ++frameTag;
        VisionFrame out = FrameBuilder.forSending(frame, tag, -1, st);
        frameTimes.sent(tag, System.nanoTime(), st == GameState.RUNNING);
        westCopies.frameSent(tag, match.tick(), st == GameState.RUNNING);
        eastCopies.frameSent(tag, match.tick(), st == GameState.RUNNING);
        vision.publish(out);
        counters.frameSent();
    }

    private void finish(GameState seen) {
        try {
            if (seen != GameState.ENDED) {
                fireStateChange(seen, GameState.ENDED);
            }
            broadcast(match.frame(), GameState.ENDED);
            vision.publishState(new GameStateChange(frameTag, GameState.ENDED));
            snapshot = buildSnapshot(GameState.ENDED);
            listeners.afterTick(snapshot);
            MatchRecorder rec = recorder;
            if (rec != null) {
                rec.finish(match);
            }
        } finally {
            ended.countDown();
        }
    }

    private void fireStateChange(GameState from, GameState to) {
        if (announcedState == to) {
            return;
        }
        announcedState = to;
        vision.publishState(new GameStateChange(frameTag, to));
        listeners.stateChanged(from, to);
    }

    private WorldSnapshot buildSnapshot(GameState st) {
        World w = match.world();
        RobotView[] robots = new RobotView[World.ROBOTS];
        for (int i = 0; i < World.ROBOTS; i++) {
            int id = World.idOf(i);
            boolean remote = setup.isRemote(id);
            robots[i] = new RobotView(id, ObjectIds.sideOf(id), w.robotX(i), w.robotY(i), w.robotHeading(i), remote,
                    remote && subscribed.contains(id), remote ? intake.appliedBy(id) : 0,
                    remote ? intake.droppedFor(id) : 0, remote && intake.inFailsafe(id), match.displayString(i));
        }
        return new WorldSnapshot(new WorldSnapshot.Time(match.tick(), match.totalTicks(), setup.tickMs(), st,
                settings.clock()), new Score(match.scoreWest(), match.scoreEast()), match.goals(),
                new WorldSnapshot.Ball(w.ballX(), w.ballY(), w.ballVx(), w.ballVy(), match.lastToucher()),
                List.of(robots), new WorldSnapshot.Traffic(counters.framesSent(), counters.lateOrMissing()),
                plan.plan());
    }

    /** Feeds the ground-truth pass accounting (from the match thread, e.g. a listener). */
    public PassTracker passes() {
        return passes;
    }

    // ---- results (after the end) ----

    public Match match() {
        return match;
    }

    public LatencyStats latency() {
        return latency;
    }

    /** Frames, late answers, lockstep time-outs and real-time overruns (read after the end). */
    public MatchCounters counters() {
        return counters;
    }

    public long sendFailures() {
        return vision.sendFailures();
    }

    /** Wall time the match thread ran, in nanos (after the end). */
    public long wallNanos() {
        return wallNanos;
    }

    /** Ends the match and waits briefly for the match thread to complete its log. */
    @Override
    public void close() {
        end();
        try {
            if (matchThread != null && !awaitEnd(Duration.ofSeconds(5))) {
                LOG.warn("match thread did not finish within 5 s");
            }
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
        }
    }
}
