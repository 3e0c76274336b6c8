package org.smas.coach.decisions;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.function.IntPredicate;
import org.smas.coach.CoachConfig;
import org.smas.coach.formation.Formation;
import org.smas.coach.formation.MarkingWatch;
import org.smas.coach.formation.ShotClockSpot;
import org.smas.coach.passes.ActivePass;
import org.smas.coach.passes.PassEnd;
import org.smas.coach.passes.PassEndCounts;
import org.smas.coach.passes.PassPlanner;
import org.smas.coach.passes.PassRules;
import org.smas.coach.passes.SupportPlay;
import org.smas.coach.roles.GoalieSwap;
import org.smas.coach.roles.RoleBook;
import org.smas.coach.roles.RoleRefresh;
import org.smas.coach.world.WorldModel;
import org.smas.protocol.CoordinationMode;
import org.smas.protocol.GameState;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.PlayerInstruction;
import org.smas.protocol.Strategy;
import org.smas.protocol.SupportSpot;
import org.smas.protocol.TeamStrategy;
import org.smas.protocol.VisionFrame;

/**
 * What the coach does with one vision frame (DESIGN.md §4), free of sockets: update the world model, run the
 * goalie swap and the pass pattern matching while the game runs, close finished passes, refresh stale
 * players, and collect the resulting instructions. Runs on the coach's decision thread only, apart from
 * {@link #welcome(int)} and the read-only {@link #currentStrategy(int)}.
 *
 * <p>Synchronized mode instructs a player only when a decision concerns it (plus the periodic refresh);
 * sequential mode instructs every permitted player on every frame. An instruction always carries the
 * player's <em>current</em> instruction: pass/catch while a pass is on, else its standing role.
 */
public final class DecisionCycle {

    private final WorldModel world;
    private final RoleBook roles;
    private final GoalieSwap goalieSwap;
    private final PassPlanner planner;
    private final RoleRefresh refresh;
    private final ActivePass pass;
    private final SupportPlay support;
    private final MarkingWatch marking = new MarkingWatch();
    private final ShotClockSpot centreSpot = new ShotClockSpot();
    /** The frame's permits, for {@link #mayHoldCentre}: one predicate for every frame, not one allocated per frame. */
    private IntPredicate permittedNow = id -> false;
    private final IntPredicate mayHoldCentre;
    private final CoordinationMode mode;
    private final AtomicInteger newcomers = new AtomicInteger();
    private final boolean[] chosen = new boolean[ObjectIds.TEAM_SIZE];
    private volatile long frame;
    /** Running frames of the current game: every frame-counted rule counts these. */
    private long gameFrame;
    /** Whether the current game has run: waiting after that sets a new game up. */
    private boolean played;
    private volatile long swaps;
    private volatile long passesPlanned;
    private final PassEndCounts passEnds = new PassEndCounts();

    public DecisionCycle(CoachConfig config) {
        this.world = new WorldModel(config.side());
        this.mayHoldCentre = s -> mayHoldCentre(world.ourId(s), permittedNow);
        CoachConfig.Roles standing = config.roles();
        this.roles = new RoleBook(config.side(), standing.formation());
        this.goalieSwap = new GoalieSwap(standing.hysteresisRadii(), standing.swapRule());
        this.refresh = new RoleRefresh(config.side());
        PassRules rules = config.passes();
        this.planner = new PassPlanner(rules);
        this.pass = new ActivePass(rules.timeoutFrames(), rules.cooldownFrames());
        this.support = new SupportPlay(standing.supporters());
        this.mode = config.mode();
    }

    WorldModel world() {
        return world;
    }

    public RoleBook roles() {
        return roles;
    }

    /** A robot just got a permit: it hears its current instruction on the next frame. Any thread. */
    public void welcome(int robotId) {
        int bit = 1 << world.ourSlot(robotId);
        newcomers.getAndUpdate(m -> m | bit);
    }

    /** Takes in a frame and decides. */
    public Decision onFrame(VisionFrame frame, IntPredicate permitted) {
        world.update(frame);
        return decide(permitted);
    }

    /** Decides on the world model as it stands (one call per frame). */
    private Decision decide(IntPredicate permitted) {
        java.util.Arrays.fill(chosen, false);
        TeamStrategy team = null;
        GameState state = world.state();
        boolean running = state == null || state == GameState.RUNNING;
        if (state == GameState.WAITING && played) {
            newGame();
        }
        played |= running;
        // only running frames count: how many waiting frames arrive before the start depends on process timing,
        // and every frame-counted rule (refresh, pass time-out, cool-down) must not (lockstep is deterministic)
        long n = gameFrame;
        if (running) {
            gameFrame++;
            frame++;
        }

        GoalieSwap.Swap swap = null;
        if (running) {
            swap = goalieSwap.decide(world, roles, permitted);
            if (swap != null) {
                swaps++;
                if (pass.involves(swap.newGoalie()) || pass.involves(swap.oldGoalie())) {
                    team = endPass(n, PassEnd.INTERRUPTED);
                }
                choose(swap.newGoalie());
                choose(swap.oldGoalie());
            }
        }
        if (running && roles.formation().adapts()) {
            adaptFormation();
        }
        if (pass.isActive()) {
            PassEnd ending = running ? pass.ending(world, n, permitted) : PassEnd.INTERRUPTED;
            if (ending != null) {
                team = endPass(n, ending);
            }
        }
        PassPlanner.PassPlan planned = null;
        if (running && pass.mayPlan(n)) {
            planned = planner.plan(world, permitted);
            if (planned != null) {
                passesPlanned++;
                pass.start(planned, n);
                choose(planned.passer());
                choose(planned.receiver());
                team = teamStrategy();
            }
        }
        if (running && !pass.isActive()) {
            SupportPlay.Change change = support.update(world, roles, permitted, n, chosen);
            if (change == SupportPlay.Change.STARTED || change == SupportPlay.Change.STOPPED) {
                team = teamStrategy();
            }
        } else if (!running && support.isActive()) {
            markSupporters();
            support.reset();
            team = teamStrategy();
        }
        if (running && roles.formation().adapts()) {
            // against man-marking the adapting formation also keeps the centre for the shot clock's restart
            permittedNow = permitted;
            centreSpot.update(world, n, marking.marking(), mayHoldCentre, chosen);
        }
        // newcomers are told on the first running frame: how many waiting frames a coach sees before the start
        // depends on process timing, and what it says on a frame must not (the instructions are on the record)
        int welcomed = running ? newcomers.getAndSet(0) : 0;
        for (int s = 0; s < ObjectIds.TEAM_SIZE; s++) {
            if ((welcomed & (1 << s)) != 0) {
                chosen[s] = true;
            }
        }
        if (mode == CoordinationMode.SEQUENTIAL) {
            for (int s = 0; s < ObjectIds.TEAM_SIZE; s++) {
                chosen[s] |= permitted.test(world.ourId(s));
            }
            team = teamStrategy();
        } else if (refresh.isRefreshFrame(n)) {
            for (int s = 0; s < ObjectIds.TEAM_SIZE; s++) {
                int id = world.ourId(s);
                if (!chosen[s] && permitted.test(id) && refresh.isStale(id, n)) {
                    chosen[s] = true;
                    team = teamStrategy();
                }
            }
        }
        if (welcomed != 0 && team == null) {
            team = teamStrategy();
        }
        return collect(n, permitted, team, swap, planned);
    }

    /** An adapting formation follows the opponents' marking: its players hear their new roles. */
    private void adaptFormation() {
        int goalie = roles.goalie();
        marking.update(world, goalie < 0 ? -1 : world.ourSlot(goalie));
        Formation wanted = marking.marking() ? roles.formation().againstMarking() : roles.formation();
        if (wanted != roles.playing()) {
            int changed = roles.play(wanted);
            for (int s = 0; s < ObjectIds.TEAM_SIZE; s++) {
                chosen[s] |= (changed & (1 << s)) != 0;
            }
        }
    }

    /** Who may go to the centre spot: a field player who drives the ball when nearest, free and permitted. */
    private boolean mayHoldCentre(int id, IntPredicate permitted) {
        int r = roles.role(id);
        return r != Strategy.GOALIE && r != Strategy.OFFSIDE && !pass.involves(id) && permitted.test(id);
    }

    private void markSupporters() {
        for (int s = 0; s < ObjectIds.TEAM_SIZE; s++) {
            chosen[s] |= support.hasSpot(s);
        }
    }

    /** Only robots with a live permit get an entry: nobody else would hear it. */
    private Decision collect(long n, IntPredicate permitted, TeamStrategy team, GoalieSwap.Swap swap,
                             PassPlanner.PassPlan planned) {
        List<PlayerInstruction> players = null;
        List<SupportSpot> spots = null;
        for (int s = 0; s < ObjectIds.TEAM_SIZE; s++) {
            int id = world.ourId(s);
            if (chosen[s] && permitted.test(id)) {
                if (players == null) {
                    players = new ArrayList<>(ObjectIds.TEAM_SIZE);
                }
                players.add(new PlayerInstruction(id, currentStrategy(id), currentObject(id)));
                // a player's instruction carries its spot: an ID without one ends its support
                if (!pass.involves(id) && (centreSpot.holds(s) || support.hasSpot(s))) {
                    if (spots == null) {
                        spots = new ArrayList<>(2);
                    }
                    spots.add(centreSpot.holds(s) ? fieldSpot(id, ShotClockSpot.SPOT_X, ShotClockSpot.SPOT_Y)
                            : fieldSpot(id, support.spotX(s), support.spotY(s)));
                }
                refresh.noteInstructed(id, n);
            }
        }
        if (players == null && team == null && swap == null && planned == null) {
            return Decision.NONE;
        }
        return new Decision(players == null ? List.of() : players, spots == null ? List.of() : spots, team, swap,
                planned);
    }

    /** A spot (team-relative) on the wire: field coordinates, as in vision frames. */
    private SupportSpot fieldSpot(int id, double x, double y) {
        return new SupportSpot(id, world.toField(x), world.toField(y));
    }

    private TeamStrategy endPass(long n, PassEnd why) {
        passEnds.increment(why);
        choose(pass.passer());
        choose(pass.receiver());
        // the team strategy goes back to none, which voids every spot on the robots: support starts afresh
        markSupporters();
        support.reset();
        pass.end(n);
        return new TeamStrategy(Strategy.TEAM_NONE, 0);
    }

    private void choose(int robotId) {
        chosen[world.ourSlot(robotId)] = true;
    }

    /** Assist the receiver during a pass (the design), the carrier during support play, else none. */
    private TeamStrategy teamStrategy() {
        if (pass.isActive()) {
            return new TeamStrategy(Strategy.TEAM_ASSIST, pass.receiver());
        }
        if (support.isActive()) {
            return new TeamStrategy(Strategy.TEAM_ASSIST, world.ourId(support.carrierSlot()));
        }
        return new TeamStrategy(Strategy.TEAM_NONE, 0);
    }

    /**
     * A game set up anew (a test series' next situation): nothing of the last game carries over. Roles, the pass,
     * its cool-down and the refresh rhythm start as in a coach just started, and every player hears its role.
     */
    private void newGame() {
        played = false;
        gameFrame = 0;
        pass.reset();
        support.reset();
        roles.reset();
        marking.reset();
        centreSpot.reset();
        refresh.reset();
        newcomers.set((1 << ObjectIds.TEAM_SIZE) - 1);
    }

    /** The strategy a player is currently told: pass/catch during a pass, else its standing role. */
    public int currentStrategy(int robotId) {
        if (pass.isActive()) {
            if (robotId == pass.passer()) {
                return Strategy.PASS;
            }
            if (robotId == pass.receiver()) {
                return Strategy.CATCH_PASS;
            }
        }
        return roles.role(robotId);
    }

    private int currentObject(int robotId) {
        if (pass.isActive()) {
            if (robotId == pass.passer()) {
                return pass.receiver();
            }
            if (robotId == pass.receiver()) {
                return pass.passer();
            }
        }
        return roles.object(robotId);
    }

    /** Frames decided so far. */
    public long frames() {
        return frame;
    }

    public long swaps() {
        return swaps;
    }

    public long passesPlanned() {
        return passesPlanned;
    }

    /** How many planned passes ended for each reason, so far (any thread: a copy). */
    public Map<String, Long> passEnds() {
        return passEnds.snapshot();
    }

    long passesEnded() {
        return passEnds.total();
    }
}
