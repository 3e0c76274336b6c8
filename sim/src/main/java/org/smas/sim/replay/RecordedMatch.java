package org.smas.sim.replay;

import org.smas.report.Score;
import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.smas.protocol.CoachInstruction;
import org.smas.protocol.GameState;
import org.smas.protocol.InstructionCopy;
import org.smas.protocol.Message;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.ProtocolCodec;
import org.smas.protocol.ProtocolException;
import org.smas.protocol.SeenObject;
import org.smas.protocol.Side;
import org.smas.protocol.VisionFrame;
import org.smas.sim.ClockMode;
import org.smas.sim.RobotView;
import org.smas.sim.WorldSnapshot;
import org.smas.sim.play.Goal;
import org.smas.sim.play.MatchSetup;
import org.smas.sim.plan.CoachPlan;
import org.smas.sim.plan.TeamPlans;
import org.smas.sim.record.DisplayLine;
import org.smas.sim.record.LogHeader;
import org.smas.sim.record.MatchLogReader;
import org.smas.sim.world.World;

/**
 * A match log read into memory as an indexed sequence of ticks, for watching it: per tick the ball, the ten
 * robots with their headings, the score and the game state as recorded, and the goals (from the score's
 * steps), the coach's plan (pass order, support spots) from the recorded instructions, and the robots' display
 * strings from the recorded changes. Tick {@code t} is the frame the robots saw before deciding tick {@code t}; the last index is the frame
 * after the last tick played. A log cut off before its end line holds the ticks up to the cut and says so in
 * {@link #note()}. Immutable after loading; no window code.
 *
 * <p>About 270 bytes a tick: a whole 60-minute match (144 000 ticks) takes some 40 MB.
 */
public final class RecordedMatch {
    private static final int BODIES = World.ROBOTS + 1;
    private static final Pattern END = Pattern.compile("ticks=(\\d+)\\s+score=(\\d+)-(\\d+)");

    private final LogHeader header;
    private final int frames;
    /** Per tick: ball x, y, then per robot x, y, heading (robots in id order 6–15). */
    private final double[] bodies;
    private final int[] scoreWest;
    private final int[] scoreEast;
    private final byte[] states;
    /** Per tick the index into {@link #plans} of the coach's plan in force. */
    private final int[] planAt;
    private final List<CoachPlan> plans;
    private final DisplayTimeline labels;
    private final List<Goal> goals;
    private final boolean truncated;
    private final String endLine;
    private final String note;

    private RecordedMatch(LogHeader header, int frames, double[] bodies, int[] scoreWest, int[] scoreEast,
                          byte[] states, int[] planAt, List<CoachPlan> plans, DisplayTimeline labels, boolean truncated,
                          String endLine) {
        this.planAt = planAt;
        this.labels = labels;
        this.plans = List.copyOf(plans);
        this.header = header;
        this.frames = frames;
        this.bodies = bodies;
        this.scoreWest = scoreWest;
        this.scoreEast = scoreEast;
        this.states = states;
        this.truncated = truncated;
        this.endLine = endLine;
        this.goals = List.copyOf(goalsOf(scoreWest, scoreEast, frames));
        this.note = noteOf();
    }

    /** Reads a log file ({@code .gz} for a compressed one). */
    public static RecordedMatch load(Path file) throws IOException {
        try (MatchLogReader reader = MatchLogReader.open(file)) {
            return read(reader);
        }
    }

    /**
     * Reads the rest of a log whose header the reader has read.
     *
     * @throws IllegalArgumentException when the log's content is not a match's: a line that is not the frame
     *                                  of the expected tick, a frame without all eleven bodies, no frame at all
     */
    public static RecordedMatch read(MatchLogReader reader) throws IOException {
        LogHeader header = reader.header();
        ProtocolCodec codec = new ProtocolCodec();
        // room for the whole match as the header announces it (within reason); grows past that
        int capacity = (int) Math.max(1, Math.min(header.setup().totalTicks() + 1, 150_001));
        double[] bodies = new double[capacity * stride()];
        int[] west = new int[capacity];
        int[] east = new int[capacity];
        byte[] states = new byte[capacity];
        int[] planAt = new int[capacity];
        List<CoachPlan> plans = new ArrayList<>(List.of(CoachPlan.NONE));
        TeamPlans tracker = new TeamPlans(); // two coaches' lines: each to its own side's plan
        DisplayTimeline labels = new DisplayTimeline();
        int n = 0;
        MatchLogReader.TickLines tick;
        while ((tick = reader.next(World.ROBOTS)) != null) {
            VisionFrame f = frame(codec, tick.frame(), n);
            if (n == west.length) {
                int grown = west.length + Math.max(1, west.length / 2);
                bodies = Arrays.copyOf(bodies, grown * stride());
                west = Arrays.copyOf(west, grown);
                east = Arrays.copyOf(east, grown);
                states = Arrays.copyOf(states, grown);
                planAt = Arrays.copyOf(planAt, grown);
            }
            CoachPlan before = tracker.plan();
            for (String line : tick.instructions()) {
                tracker.apply(instruction(codec, line, n), n);
            }
            if (tracker.plan() != before) {
                plans.add(tracker.plan());
            }
            planAt[n] = plans.size() - 1;
            for (String line : tick.displays()) {
                DisplayLine d = display(line, n);
                labels.set(World.indexOf(d.robotId()), n + 1, d.text());
            }
            int at = n * stride();
            SeenObject ball = body(f, ObjectIds.BALL, n);
            bodies[at] = ball.x();
            bodies[at + 1] = ball.y();
            for (int i = 0; i < World.ROBOTS; i++) {
                SeenObject r = body(f, World.idOf(i), n);
                int k = at + 2 + 3 * i;
                bodies[k] = r.x();
                bodies[k + 1] = r.y();
                bodies[k + 2] = r.heading();
            }
            west[n] = f.scoreWest();
            east[n] = f.scoreEast();
            states[n] = (byte) (f.state() == null ? GameState.RUNNING : f.state()).code();
            n++;
            if (tick.actions().isEmpty()) {
                // the frame after the last tick played; then the end line
                if (reader.next(World.ROBOTS) != null) {
                    throw new IllegalArgumentException("tick " + n + ": the log goes on after its final frame");
                }
                break;
            }
        }
        if (n == 0) {
            throw new IllegalArgumentException(reader.truncated()
                    ? "the log stops before its first tick (nothing recorded after the header)"
                    : "the log holds no tick");
        }
        return new RecordedMatch(header, n, bodies, west, east, states, planAt, plans, labels, reader.truncated(),
                reader.endLine());
    }

    private static int stride() {
        return 2 + 3 * World.ROBOTS;
    }

    private static VisionFrame frame(ProtocolCodec codec, String line, int expectedTick) {
        Message m;
        try {
            m = codec.decode(line);
        } catch (ProtocolException e) {
            throw new IllegalArgumentException("tick " + expectedTick + ": unreadable frame line (" + e.getMessage()
                    + ")");
        }
        if (!(m instanceof VisionFrame f)) {
            throw new IllegalArgumentException("tick " + expectedTick + ": expected a vision frame (CH 1), found '"
                    + abbreviate(line) + "'");
        }
        long t = f.tick() >= 0 ? f.tick() : f.tag();
        if (t != expectedTick) {
            throw new IllegalArgumentException("frame of tick " + t + " where tick " + expectedTick
                    + " was expected");
        }
        return f;
    }

    private static CoachInstruction instruction(ProtocolCodec codec, String line, int tick) {
        try {
            if (codec.decode(line) instanceof InstructionCopy c) {
                return c.instruction();
            }
        } catch (ProtocolException e) {
            // reported below
        }
        throw new IllegalArgumentException("tick " + tick + ": unreadable instruction line '" + abbreviate(line) + "'");
    }

    /** A display-string line of tick {@code tick}, for one of the ten robots. */
    static DisplayLine display(String line, long tick) {
        DisplayLine d = DisplayLine.parse(line);
        if (d.tick() != tick || !ObjectIds.isRobot(d.robotId())) {
            throw new IllegalArgumentException("tick " + tick + ": display-string line '" + abbreviate(line)
                    + "' is not of this tick and a robot");
        }
        return d;
    }

    private static SeenObject body(VisionFrame f, int id, int tick) {
        SeenObject o = f.object(id);
        if (o == null) {
            throw new IllegalArgumentException("tick " + tick + ": the frame lacks object " + id);
        }
        return o;
    }

    private static String abbreviate(String s) {
        return s.length() <= 60 ? s : s.substring(0, 57) + "...";
    }

    /** A goal is the step from tick t to t + 1 after which a score is higher: {@code Goal(t, side)}, as the match counts it. */
    private static List<Goal> goalsOf(int[] west, int[] east, int n) {
        List<Goal> out = new ArrayList<>();
        for (int t = 0; t + 1 < n; t++) {
            for (int k = west[t]; k < west[t + 1]; k++) {
                out.add(new Goal(t, Side.WEST));
            }
            for (int k = east[t]; k < east[t + 1]; k++) {
                out.add(new Goal(t, Side.EAST));
            }
        }
        return out;
    }

    private String noteOf() {
        MatchSetup setup = header.setup();
        String played = clock(lastTick()) + " of " + clock(setup.totalTicks());
        if (truncated) {
            return "The log stops at tick " + lastTick() + " (" + played + ") without its end line: the recording"
                    + " was cut off (a killed simulator?). Showing what it holds.";
        }
        if (endLine != null) {
            Matcher m = END.matcher(endLine);
            if (m.find()) {
                long ticks = Long.parseLong(m.group(1));
                if (ticks != lastTick()) {
                    return "The end line says " + ticks + " ticks; the log holds " + lastTick() + ".";
                }
                int w = Integer.parseInt(m.group(2));
                int e = Integer.parseInt(m.group(3));
                if (w != scoreWest(lastTick()) || e != scoreEast(lastTick())) {
                    return "The end line says " + w + "-" + e + "; the last frame shows " + scoreWest(lastTick())
                            + "-" + scoreEast(lastTick()) + ".";
                }
            }
        }
        if (lastTick() < setup.totalTicks()) {
            return "The match was ended early, at " + played + ".";
        }
        return null;
    }

    private String clock(long tick) {
        long tenths = tick * header.setup().tickMs() / 100;
        return String.format(Locale.ROOT, "%d:%02d.%d", tenths / 600, tenths / 10 % 60, tenths % 10);
    }

    // ---- what the log holds ----

    public LogHeader header() {
        return header;
    }

    public MatchSetup setup() {
        return header.setup();
    }

    public int tickMs() {
        return header.setup().tickMs();
    }

    /** The last tick held: the ticks played, or where a cut-off log stops. Ticks run from 0 to this. */
    public long lastTick() {
        return frames - 1;
    }

    /** Simulated seconds at a tick. */
    public double seconds(long tick) {
        return tick * tickMs() / 1000.0;
    }

    /** Whether the log stopped before its end line. */
    public boolean truncated() {
        return truncated;
    }

    /** The end line, or {@code null} for a cut-off log. */
    public String endLine() {
        return endLine;
    }

    /**
     * One sentence on how the log ends when that is not as a whole match should (cut off, ended early, an end
     * line that disagrees with the frames), or {@code null}.
     */
    public String note() {
        return note;
    }

    /** Every goal, in order. */
    public List<Goal> goals() {
        return goals;
    }

    /** Goals scored before the frame of {@code tick}. */
    public List<Goal> goalsBefore(long tick) {
        int n = 0;
        while (n < goals.size() && goals.get(n).tick() < tick) {
            n++;
        }
        return goals.subList(0, n);
    }

    public int scoreWest(long tick) {
        return scoreWest[index(tick)];
    }

    public int scoreEast(long tick) {
        return scoreEast[index(tick)];
    }

    /** The coach's plan in force at a tick (after the instructions recorded with it). */
    public CoachPlan plan(long tick) {
        return plans.get(planAt[index(tick)]);
    }

    public GameState state(long tick) {
        return GameState.fromCode(states[index(tick)]);
    }

    public double ballX(long tick) {
        return bodies[index(tick) * stride()];
    }

    public double ballY(long tick) {
        return bodies[index(tick) * stride() + 1];
    }

    /** A robot's position and heading at a tick: {@code {x, y, heading}}. */
    public double[] robot(long tick, int robotId) {
        if (!ObjectIds.isRobot(robotId)) {
            throw new IllegalArgumentException("not a robot id: " + robotId);
        }
        int k = index(tick) * stride() + 2 + 3 * (robotId - ObjectIds.WEST_FIRST);
        return new double[] {bodies[k], bodies[k + 1], bodies[k + 2]};
    }

    /**
     * The tick as a view draws it. The ball's velocity is its displacement to the next tick; robots commanded
     * over the network are marked remote (their link state is not recorded).
     */
    public WorldSnapshot snapshot(long tick) {
        int t = index(tick);
        int at = t * stride();
        RobotView[] robots = new RobotView[World.ROBOTS];
        MatchSetup setup = header.setup();
        for (int i = 0; i < World.ROBOTS; i++) {
            int id = World.idOf(i);
            int k = at + 2 + 3 * i;
            robots[i] = new RobotView(id, ObjectIds.sideOf(id), bodies[k], bodies[k + 1], bodies[k + 2],
                    setup.isRemote(id), false, 0, 0, false, labels.at(i, t));
        }
        int next = Math.min(t + 1, frames - 1);
        int prev = next == t ? Math.max(0, t - 1) : t;
        double dt = (next - prev) * setup.dt();
        double vx = dt > 0 ? (bodies[next * stride()] - bodies[prev * stride()]) / dt : 0;
        double vy = dt > 0 ? (bodies[next * stride() + 1] - bodies[prev * stride() + 1]) / dt : 0;
        return new WorldSnapshot(new WorldSnapshot.Time(t, setup.totalTicks(), setup.tickMs(), state(t),
                ClockMode.of(setup)), new Score(scoreWest[t], scoreEast[t]), goalsBefore(t),
                new WorldSnapshot.Ball(bodies[at], bodies[at + 1], vx, vy, 0), List.of(robots),
                new WorldSnapshot.Traffic(t + 1L, 0), plan(t));
    }

    private int index(long tick) {
        if (tick < 0 || tick >= frames) {
            throw new IndexOutOfBoundsException("tick " + tick + " outside 0.." + lastTick());
        }
        return (int) tick;
    }
}
