package org.smas.sim.play;

import java.util.ArrayList;
import java.util.List;
import java.util.function.IntFunction;
import org.smas.protocol.GameState;
import org.smas.protocol.Side;
import org.smas.protocol.VisionFrame;
import org.smas.sim.world.Referee;
import org.smas.sim.world.World;

/**
 * The deterministic heart of a match: a {@link World} and its {@link Referee} stepped tick by tick, with
 * every robot's {@link Pilot} deciding on the tick's frame. Holds no clock and no sockets: the live engine
 * and the replay drive the same class, so the same seed and commands give the same match bit for bit.
 *
 * <p>One tick is {@link #decide()} then {@link #advance()}; the frame of the tick is built once and shared.
 */
public final class Match {
    private final MatchSetup setup;
    private final World world;
    private final Referee referee;
    private final Pilot[] pilots = new Pilot[World.ROBOTS];
    private final RobotCommand[] commands = new RobotCommand[World.ROBOTS];
    private final List<Goal> goals = new ArrayList<>();
    /** Immutable copy of {@link #goals}, rebuilt only when a goal is scored (read every tick by snapshots). */
    private List<Goal> goalsView = List.of();
    private final double dt;
    private final long totalTicks;
    private long tick;
    private VisionFrame frame;
    private int lastToucher;
    private Referee.Call lastCall = Referee.Call.PLAY_ON;

    /** A match at its opening kick-off; {@code pilotOf} gives the pilot of each robot id. */
    public Match(MatchSetup setup, IntFunction<Pilot> pilotOf) {
        this.setup = setup;
        this.world = new World(setup.seed());
        this.referee = new Referee(setup.dt());
        this.dt = setup.dt();
        this.totalTicks = setup.totalTicks();
        for (int i = 0; i < World.ROBOTS; i++) {
            pilots[i] = pilotOf.apply(World.idOf(i));
            if (pilots[i] == null) {
                throw new IllegalArgumentException("no pilot for robot " + World.idOf(i));
            }
        }
        referee.openMatch(world);
        for (int i = 0; i < World.ROBOTS; i++) {
            commands[i] = RobotCommand.stop(world.robotHeading(i));
        }
        frame = buildFrame();
    }

    /**
     * Sets up a situation before the first tick (a test scenario instead of the kick-off): {@code setup} places
     * robots and ball; the first frame then shows them, and every robot starts standing.
     */
    public void arrange(java.util.function.Consumer<World> setup) {
        if (tick != 0) {
            throw new IllegalStateException("a match can be arranged only before its first tick");
        }
        setup.accept(world);
        for (int i = 0; i < World.ROBOTS; i++) {
            commands[i] = RobotCommand.stop(world.robotHeading(i));
        }
        frame = buildFrame();
    }

    /** Every pilot decides on this tick's frame; the commands take effect in the next {@link #advance()}. */
    public void decide() {
        for (int i = 0; i < World.ROBOTS; i++) {
            RobotCommand c = pilots[i].decide(frame);
            if (c != null) {
                commands[i] = c;
            }
            RobotCommand k = commands[i];
            world.command(i, k.heading(), k.speed(), k.kick());
        }
    }

    /** Steps the world one tick, applies the rules and builds the next frame. Returns the referee's call. */
    public Referee.Call advance() {
        if (finished()) {
            throw new IllegalStateException("match already finished at tick " + tick);
        }
        world.step(dt);
        if (world.touchedBy() != 0) {
            lastToucher = world.touchedBy();
        }
        lastCall = referee.judge(world);
        if (lastCall == Referee.Call.WEST_SCORES || lastCall == Referee.Call.EAST_SCORES) {
            goals.add(new Goal(tick, lastCall == Referee.Call.WEST_SCORES ? Side.WEST : Side.EAST));
            goalsView = List.copyOf(goals);
        }
        tick++;
        frame = buildFrame();
        return lastCall;
    }

    /** {@link #decide()} then {@link #advance()}. */
    public Referee.Call playTick() {
        decide();
        return advance();
    }

    /** Plays every remaining tick. */
    public void playToEnd() {
        while (!finished()) {
            playTick();
        }
    }

    private VisionFrame buildFrame() {
        return FrameBuilder.build(world, referee, tick, finished() ? GameState.ENDED : GameState.RUNNING,
                setup.lockstep());
    }

    public boolean finished() {
        return tick >= totalTicks;
    }

    /** The frame of the current tick (deterministic form: tag = tick, no send time). */
    public VisionFrame frame() {
        return frame;
    }

    public long tick() {
        return tick;
    }

    public long totalTicks() {
        return totalTicks;
    }

    public MatchSetup setup() {
        return setup;
    }

    /** The command robot {@code index} got in the last {@link #decide()}. */
    public RobotCommand command(int index) {
        return commands[index];
    }

    /**
     * The label robot {@code index}'s team shows under it ({@link DisplayString#NONE} for none), as its pilot gives
     * it: cleaned where it came in (the team's host, the action intake); match thread.
     */
    public String displayString(int index) {
        String given = pilots[index].displayString();
        return given == null ? DisplayString.NONE : given;
    }

    /** Every goal so far (immutable). */
    public List<Goal> goals() {
        return goalsView;
    }

    public int scoreWest() {
        return referee.scoreWest();
    }

    public int scoreEast() {
        return referee.scoreEast();
    }

    /** Id of the robot that last touched the ball, or 0 before anyone did. */
    public int lastToucher() {
        return lastToucher;
    }

    /** The referee's call on the last step. */
    public Referee.Call lastCall() {
        return lastCall;
    }

    /** Read access to the bodies (match thread only). */
    public World world() {
        return world;
    }
}
