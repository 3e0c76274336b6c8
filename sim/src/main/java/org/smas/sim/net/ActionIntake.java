package org.smas.sim.net;

import java.net.InetSocketAddress;
import java.util.EnumMap;
import java.util.Map;
import java.util.concurrent.atomic.AtomicLong;
import java.util.concurrent.atomic.AtomicLongArray;
import java.util.concurrent.atomic.AtomicReferenceArray;
import java.util.concurrent.atomic.LongAdder;
import java.util.function.IntPredicate;
import java.util.function.LongSupplier;
import org.smas.protocol.ActionOp;
import org.smas.protocol.CodedAction;
import org.smas.protocol.Message;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.RobotAction;
import org.smas.sim.play.DisplayString;
import org.smas.sim.play.RobotCommand;
import org.smas.sim.stats.LatencyStats;
import org.smas.transport.MessageHandler;

/**
 * Where robot actions arrive ({@code CH 7}, long or short form): keeps the latest valid action of every
 * remote robot for the next tick to apply, and drops (and counts, by {@link DropReason}) actions for robots
 * that are not remote, with non-finite values or with out-of-range codes. Speeds are clamped to 0..1.
 *
 * <p>Failsafe: a remote robot whose last valid action is older than the failsafe time (real-time clock)
 * stops until actions resume.
 *
 * <p>{@link #onMessage} runs on the transport thread; {@link #next} on the match thread.
 */
public final class ActionIntake implements MessageHandler {
    private static final int SLOTS = ObjectIds.EAST_LAST + 1;
    private static final int LONG_FORM = -1;
    private static final int CAUSES = DropReason.values().length;

    /** An accepted action waiting to be applied: the long form ({@code code} −1) or a short code. */
    private record Pending(long seq, long tag, int code, double steer, double speed, boolean kick, long receivedNanos,
                           int passTo, String displayString) {
    }

    private final IntPredicate isRemote;
    private final long failsafeNanos;
    private final LongSupplier nanoClock;
    private final FrameTimes frameTimes;
    private final LatencyStats latency;
    private final AtomicReferenceArray<Pending> latest = new AtomicReferenceArray<>(SLOTS);
    private final AtomicLongArray answered = new AtomicLongArray(SLOTS);
    private final AtomicLongArray appliedSeq = new AtomicLongArray(SLOTS);
    private final AtomicLongArray appliedPerRobot = new AtomicLongArray(SLOTS);
    private final AtomicLongArray droppedPerRobot = new AtomicLongArray(SLOTS);
    /** Per robot and cause: index {@code id * CAUSES + reason.ordinal()}. */
    private final AtomicLongArray droppedPerRobotByCause = new AtomicLongArray(SLOTS * CAUSES);
    private final AtomicLongArray acceptedPerRobot = new AtomicLongArray(SLOTS);
    private final AtomicLongArray lastResponseMicros = new AtomicLongArray(SLOTS);
    private final boolean[] failsafe = new boolean[SLOTS];
    /** Receiver of the pass kick in the command {@link #next} gave each robot last, else 0 (match thread). */
    private final int[] appliedPassTo = new int[SLOTS];
    /** The label each robot shows as of the last {@link #next}: the latest one its applied actions carried. */
    private final String[] displayString = new String[SLOTS];
    private final AtomicLong seq = new AtomicLong();
    private final Map<DropReason, LongAdder> dropped = new EnumMap<>(DropReason.class);
    private final LongAdder applied = new LongAdder();
    private final LongAdder clamped = new LongAdder();
    private final LongAdder failsafeStops = new LongAdder();
    private volatile Runnable onAction = () -> { };
    private volatile ControlGuard guard;

    /**
     * @param isRemote      which robot ids are remote-controlled
     * @param failsafeMillis stop a remote robot whose actions stopped for longer than this
     * @param nanoClock     monotonic clock (System::nanoTime; tests pass their own)
     * @param frameTimes    send times of frames, for response times
     * @param latency       where response, decision and network times go
     */
    public ActionIntake(IntPredicate isRemote, long failsafeMillis, LongSupplier nanoClock, FrameTimes frameTimes,
                        LatencyStats latency) {
        if (failsafeMillis <= 0) {
            throw new IllegalArgumentException("failsafe time must be positive: " + failsafeMillis);
        }
        this.isRemote = isRemote;
        this.failsafeNanos = failsafeMillis * 1_000_000L;
        this.nanoClock = nanoClock;
        this.frameTimes = frameTimes;
        this.latency = latency;
        for (DropReason r : DropReason.values()) {
            dropped.put(r, new LongAdder());
        }
        for (int i = 0; i < SLOTS; i++) {
            answered.set(i, -1);
            appliedSeq.set(i, -1);
        }
    }

    /** Admits only actions from each robot's permit holder (default: from anyone). */
    public void guardWith(ControlGuard g) {
        this.guard = g;
    }

    /** The guard in use, or {@code null}. */
    public ControlGuard guard() {
        return guard;
    }

    /** Called after every accepted action (the lockstep clock wakes up on it). */
    public void onAction(Runnable r) {
        this.onAction = r;
    }

    @Override
    public void onMessage(Message m, InetSocketAddress sender) {
        long now = nanoClock.getAsLong();
        if (m instanceof RobotAction a) {
            if (!admissible(a.robotId()) || !permitted(a.robotId(), sender)) {
                return;
            }
            if (!Double.isFinite(a.steer()) || !Double.isFinite(a.speed())) {
                drop(DropReason.NON_FINITE, a.robotId());
                return;
            }
            if (!ActionOp.isLongOp(a.op())) {
                drop(DropReason.BAD_CODE, a.robotId());
                return;
            }
            double speed = a.speed();
            if (speed < 0 || speed > 1) {
                clamped.increment();
                speed = speed < 0 ? 0 : 1;
            }
            accept(a.robotId(), a.tag(), LONG_FORM, a.steer(), speed, a.kick(), now, a.decisionMicros(),
                    a.kick() ? a.passTo() : 0, a.displayString());
        } else if (m instanceof CodedAction c) {
            if (!admissible(c.robotId()) || !permitted(c.robotId(), sender)) {
                return;
            }
            if (!ActionOp.isShortCode(c.code())) {
                drop(DropReason.BAD_CODE, c.robotId());
                return;
            }
            accept(c.robotId(), c.tag(), c.code(), 0, 0, c.code() == ActionOp.CODE_KICK, now, -1, 0, null);
        } else {
            dropped.get(DropReason.NOT_AN_ACTION).increment();
        }
    }

    private boolean admissible(int robotId) {
        if (!ObjectIds.isRobot(robotId)) {
            dropped.get(DropReason.UNKNOWN_ROBOT).increment();
            return false;
        }
        if (!isRemote.test(robotId)) {
            drop(DropReason.NOT_REMOTE, robotId);
            return false;
        }
        return true;
    }

    private boolean permitted(int robotId, InetSocketAddress sender) {
        ControlGuard g = guard;
        if (g != null && !g.admits(robotId, sender)) {
            drop(DropReason.NOT_PERMITTED, robotId);
            return false;
        }
        return true;
    }

    private void accept(int id, long tag, int code, double steer, double speed, boolean kick, long now,
                        long decisionMicros, int passTo, String label) {
        if (tag > frameTimes.latestTag()) {
            drop(DropReason.UNKNOWN_FRAME, id);
            return;
        }
        if (tag < answered.get(id)) {
            drop(DropReason.STALE, id);
            return;
        }
        Pending p = new Pending(seq.incrementAndGet(), tag, code, steer, speed, kick, now, passTo,
                label == null ? null : DisplayString.clean(label));
        Pending before = latest.getAndSet(id, p);
        if (before != null && before.seq() > appliedSeq.get(id)) {
            drop(DropReason.SUPERSEDED, id);
        }
        answered.accumulateAndGet(id, tag, Math::max);
        acceptedPerRobot.incrementAndGet(id);
        long sent = frameTimes.sentAt(tag);
        if (sent >= 0) {
            long micros = (now - sent) / 1_000;
            if (frameTimes.inPlay(tag)) {
                latency.record(micros, decisionMicros);
            }
            lastResponseMicros.set(id, micros);
        }
        onAction.run();
    }

    private void drop(DropReason reason, int robotId) {
        dropped.get(reason).increment();
        droppedPerRobot.incrementAndGet(robotId);
        droppedPerRobotByCause.incrementAndGet(robotId * CAUSES + reason.ordinal());
    }

    /**
     * The command a remote robot gets this tick: its latest action (a short code resolved against the
     * previous command), or a stop when it never sent one or its actions stopped for longer than the failsafe
     * time. Match thread only.
     */
    public RobotCommand next(int id, RobotCommand previous) {
        appliedPassTo[id] = 0;
        Pending p = latest.get(id);
        if (p == null) {
            return RobotCommand.stop(previous.heading());
        }
        long now = nanoClock.getAsLong();
        if (now - p.receivedNanos() > failsafeNanos) {
            if (!failsafe[id]) {
                failsafe[id] = true;
                failsafeStops.increment();
            }
            return RobotCommand.stop(previous.heading());
        }
        failsafe[id] = false;
        appliedPassTo[id] = p.code() == LONG_FORM ? p.passTo() : 0;
        if (appliedSeq.get(id) != p.seq()) {
            appliedSeq.set(id, p.seq());
            if (p.displayString() != null) {
                displayString[id] = p.displayString();
            }
            applied.increment();
            appliedPerRobot.incrementAndGet(id);
        }
        return switch (p.code()) {
            case LONG_FORM -> new RobotCommand(p.steer(), p.speed(), p.kick());
            case ActionOp.CODE_STOP -> RobotCommand.stop(previous.heading());
            case ActionOp.CODE_KICK -> new RobotCommand(previous.heading(), 0, true);
            default -> previous;
        };
    }

    /**
     * The intended receiver when the command {@link #next} last gave this robot kicks on a pass instruction
     * ({@code RobotAction.passTo}), else 0. Match thread only.
     */
    public int passTo(int id) {
        return id >= 0 && id < SLOTS ? appliedPassTo[id] : 0;
    }

    /**
     * The label robot {@code id}'s team shows under it (TeamBots' {@code setDisplayString}, {@code RobotAction
     * .displayString}), cleaned by the {@link DisplayString} rules, as of the last {@link #next}: the latest label an
     * applied action carried (an action without one changes nothing), {@code null} before any. Match thread only.
     */
    public String displayString(int id) {
        return id >= 0 && id < SLOTS ? displayString[id] : null;
    }

    /** Whether the robot has answered the frame with this tag (or a later one). */
    public boolean hasAnswered(int id, long tag) {
        return answered.get(id) >= tag;
    }

    /** Whether the failsafe holds this robot (as of the last {@link #next}). */
    public boolean inFailsafe(int id) {
        return failsafe[id];
    }

    public long appliedBy(int id) {
        return appliedPerRobot.get(id);
    }

    /** Actions accepted from this robot (frames it answered), applied or not yet. */
    public long acceptedFrom(int id) {
        return acceptedPerRobot.get(id);
    }

    /** Response time of this robot's latest action whose frame is known, in µs, or 0 before any. */
    public long lastResponseMicros(int id) {
        return lastResponseMicros.get(id);
    }

    public long droppedFor(int id) {
        return droppedPerRobot.get(id);
    }

    /** Actions of robot {@code id} dropped for {@code reason}. */
    public long droppedFor(int id, DropReason reason) {
        return droppedPerRobotByCause.get(id * CAUSES + reason.ordinal());
    }

    /** Actions taken into effect by a tick. */
    public long applied() {
        return applied.sum();
    }

    public long clamped() {
        return clamped.sum();
    }

    public long failsafeStops() {
        return failsafeStops.sum();
    }

    public long dropped(DropReason reason) {
        return dropped.get(reason).sum();
    }

    public long droppedTotal() {
        long n = 0;
        for (LongAdder a : dropped.values()) {
            n += a.sum();
        }
        return n;
    }
}
