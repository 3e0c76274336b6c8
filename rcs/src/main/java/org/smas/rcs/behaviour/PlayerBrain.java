package org.smas.rcs.behaviour;

import java.util.Objects;

import org.smas.protocol.CoachInstruction;
import org.smas.protocol.GameState;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.Strategy;
import org.smas.protocol.VisionFrame;

/**
 * The decision making of one robot: vision frame (+ the latest coach instructions) → {@link Command}.
 * No sockets, no clocks, no randomness: the same brain runs in an RCS process and inside the simulator.
 *
 * <p>Priority each frame (DESIGN.md §5): pass (if told) → catch pass (if told, for a limited number of frames) →
 * assist (if told and able) → own role. A {@link TeamStyle#DMOD} brain ignores instructions and plays the
 * role of its player number.
 *
 * <p>Not thread-safe: one thread drives a brain (its fuzzy evaluators are confined to it).
 */
public final class PlayerBrain {
    private final int robotId;
    private final TeamStyle style;
    private final WorldView view;
    private final Move move = new Move();
    private final Orders orders;

    private final Goalie goalie;
    private final Backup backup;
    private final Offside offside;
    private final DriveBall driveBall;
    private final Center center;
    private final Pass pass;
    private final CatchPass catchPass;
    private final Assist assist;
    private final Support support;
    private final Sweeper sweeper;
    private final Forward forward;

    private double lastHeading;
    /** Whether the current game has run: waiting after that sets a new game up. */
    private boolean played;
    /** The receiver when this frame's command kicks on a pass order, else 0. */
    private int passKickTo;
    private long passOrders;
    private long passesKicked;
    private long catches;

    public PlayerBrain(int robotId, TeamStyle style, FuzzyRules rules) {
        if (!ObjectIds.isRobot(robotId)) {
            throw new IllegalArgumentException("not a robot id: " + robotId);
        }
        this.robotId = robotId;
        this.style = Objects.requireNonNull(style, "style");
        Objects.requireNonNull(rules, "rules");
        this.view = new WorldView(robotId);
        this.orders = new Orders(robotId);
        ObstacleAvoidance avoidance = new ObstacleAvoidance(rules.avoidance());
        PassAngleControl passAngle = new PassAngleControl(rules.passAngle());
        BallControl ballControl = new BallControl(avoidance);
        this.driveBall = new DriveBall(ballControl, style);
        this.goalie = new Goalie(ballControl, avoidance, style);
        this.backup = new Backup(driveBall, avoidance);
        this.offside = new Offside(avoidance);
        this.center = new Center(driveBall, avoidance);
        this.pass = new Pass(ballControl, passAngle, driveBall, goalie);
        this.catchPass = new CatchPass(avoidance, passAngle, style);
        this.assist = new Assist(avoidance);
        this.support = new Support(avoidance);
        this.sweeper = new Sweeper(driveBall, avoidance);
        this.forward = new Forward(driveBall, avoidance);
        this.lastHeading = ObjectIds.sideOf(robotId).attackSign() > 0 ? 0 : Math.PI;
    }

    public int robotId() {
        return robotId;
    }

    public TeamStyle style() {
        return style;
    }

    /** Takes the parts of a coach instruction that concern this robot (ignored by the DMOD style). */
    public void instruct(CoachInstruction instruction) {
        if (!style.followsCoach() || instruction == null) {
            return;
        }
        switch (orders.apply(instruction)) {
            case PASS -> {
                pass.start();
                passOrders++;
            }
            case CATCH -> catchPass.start();
            default -> {
            }
        }
    }

    /** Decides this frame's command. Stands still when the game is not running or I am not in the frame. */
    public Command decide(VisionFrame frame) {
        passKickTo = 0;
        orders.tick();
        if (!view.update(frame)) {
            return Command.stop(lastHeading);
        }
        lastHeading = view.toFieldHeading(view.heading());
        GameState state = frame.state();
        if (state != null && state != GameState.RUNNING) {
            if (state == GameState.WAITING && played) {
                // waiting after the game ran: a new one is set up (a test series' next situation)
                played = false;
                orders.newGame();
            }
            return Command.stop(lastHeading);
        }
        played = true;
        if (style.followsCoach()) {
            playCoached();
        } else {
            playRole(Strategy.initialRole(robotId));
        }
        return new Command(view.toFieldHeading(move.heading), move.speed, move.kick);
    }

    private void playCoached() {
        if (orders.passing()) {
            if (!pass.act(view, orders.passTo(), orders.role() == Strategy.GOALIE, move)) {
                passKickTo = pass.passKick() ? orders.passTo() : 0;
                return;
            }
            if (pass.kicked()) {
                passesKicked++;
            }
            orders.passDone();
        }
        if (orders.catching() && !catchPass.waiting(view)) {
            if (catchPass.act(view, move)) {
                if (catchPass.caught()) {
                    catches++;
                }
                orders.catchDone();
            }
            return;
        }
        if (orders.supporting()
                && support.act(view, view.teamPoint(orders.spotX(), orders.spotY()), orders.role(), move)) {
            return;
        }
        if (orders.assisting() && assist.act(view, orders.assistOf(), orders.role(), move)) {
            return;
        }
        playRole(orders.role());
    }

    private void playRole(int role) {
        switch (role) {
            case Strategy.GOALIE -> goalie.act(view, move);
            case Strategy.BACKUP -> backup.act(view, move);
            case Strategy.OFFSIDE -> offside.act(view, move);
            case Strategy.DRIVE_BALL -> driveBall.act(view, move);
            case Strategy.SWEEPER -> sweeper.act(view, move);
            case Strategy.FORWARD -> forward.act(view, move);
            default -> center.act(view, move);
        }
    }

    /** The active player strategy code ({@link Strategy}): pass or catch while told, else the standing role. */
    public int currentRole() {
        return style.followsCoach() ? orders.current() : Strategy.initialRole(robotId);
    }

    /** The teammate this robot assists (team strategy assist), or 0. */
    public int assisting() {
        return style.followsCoach() && orders.assisting() ? orders.assistOf() : 0;
    }

    /**
     * The intended receiver when the command of the last {@link #decide} kicks on a pass order, else 0: the RCS
     * puts it on the action ({@code RobotAction.passTo}) so the simulator can judge the pass from ground truth.
     */
    public int passKickTo() {
        return passKickTo;
    }

    /** Pass orders received (a repeated order for the same pass counts once). */
    public long passOrders() {
        return passOrders;
    }

    /** Passes kicked (the ball left my kicker faster than a push). */
    public long passesKicked() {
        return passesKicked;
    }

    /** Catch orders that ended with the ball at my feet. */
    public long catches() {
        return catches;
    }

    /** This brain's current world view (for tests and tools; refilled by every {@link #decide}). */
    WorldView view() {
        return view;
    }
}
