package org.smas.teambots.host;

import EDU.gatech.cc.is.abstractrobot.ControlSystemS;
import java.util.SplittableRandom;
import java.util.function.Consumer;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.Side;
import org.smas.protocol.VisionFrame;
import org.smas.sim.play.Pilot;
import org.smas.sim.play.RobotCommand;

/**
 * A TeamBots team driving one side's five robots in a match (or some of them: an RCS plays one), one
 * control-system instance per robot played, all from the side's own class loader. Lifecycle as the TeamBots runner: {@code configure()} on every robot in id order,
 * then {@code trialInit()}, both before the first step (so the first frame's goal vectors are valid); then one
 * {@code takeStep()} per robot per tick; {@link #finish()} calls {@code trialEnd()} and {@code quit()}.
 *
 * <p>A robot whose step throws keeps its previous command for that tick; the first failure of each robot is
 * written to the team's console. Match thread only.
 */
public final class TeamBotsSide {
    /** The display string a TeamBots robot starts with: no label. */
    private static final String BLANK = "blank";

    private final Side side;
    private final FieldView view = new FieldView();
    private final HostedRobot[] robots = new HostedRobot[ObjectIds.TEAM_SIZE];
    /** By player index; {@code null} for a robot this side does not play (another JVM plays it). */
    private final ControlSystemS[] controls;
    private final long[] failures = new long[ObjectIds.TEAM_SIZE];
    private final Consumer<String> console;
    private boolean started;
    private boolean finished;

    TeamBotsSide(Side side, ControlSystemS[] controls, int tickMs, long seed, Consumer<String> console) {
        this.side = side;
        this.controls = controls;
        this.console = console;
        TeamMessages messages = new TeamMessages();
        SplittableRandom seeds = new SplittableRandom(seed);
        for (int i = 0; i < robots.length; i++) {
            robots[i] = new HostedRobot(ObjectIds.firstId(side) + i, view, messages, tickMs);
            long robotSeed = seeds.nextLong(); // drawn for every robot: a robot's seed is the same however many play
            if (controls[i] != null) {
                controls[i].init(robots[i], robotSeed);
            }
        }
    }

    /** The pilot of robot {@code robotId} of this side; its display string is the team's label for the robot. */
    public Pilot pilot(int robotId) {
        int i = index(robotId);
        return new Pilot() {
            @Override
            public RobotCommand decide(VisionFrame frame) {
                return step(i, frame);
            }

            @Override
            public String displayString() {
                String s = robots[i].displayString();
                return BLANK.equals(s) ? null : s; // TeamBots draws no label for its initial "blank"
            }
        };
    }

    /** How many steps threw, over the side's robots. */
    public long failures() {
        long n = 0;
        for (long f : failures) {
            n += f;
        }
        return n;
    }

    private int index(int robotId) {
        if (!ObjectIds.isRobot(robotId) || ObjectIds.sideOf(robotId) != side
                || controls[robotId - ObjectIds.firstId(side)] == null) {
            throw new IllegalArgumentException("robot " + robotId + " does not play " + side + " here");
        }
        return robotId - ObjectIds.firstId(side);
    }

    private RobotCommand step(int i, VisionFrame frame) {
        view.update(frame);
        if (!started) {
            started = true;
            onEveryRobot("configure", ControlSystemS::configure);
            onEveryRobot("trialInit", ControlSystemS::trialInit);
        }
        robots[i].beginStep();
        return guarded(i, "takeStep", controls[i]::takeStep) ? robots[i].command() : null;
    }

    /** Ends the trial: {@code trialEnd()} then {@code quit()} on every robot, once. */
    public void finish() {
        if (finished || !started) {
            return;
        }
        finished = true;
        onEveryRobot("trialEnd", ControlSystemS::trialEnd);
        onEveryRobot("quit", ControlSystemS::quit);
    }

    /** One lifecycle call on every robot played here, in id order. */
    private void onEveryRobot(String what, java.util.function.Consumer<ControlSystemS> call) {
        for (int k = 0; k < controls.length; k++) {
            ControlSystemS c = controls[k];
            if (c != null) {
                guarded(k, what, () -> call.accept(c));
            }
        }
    }

    private boolean guarded(int i, String what, Runnable call) {
        try {
            call.run();
            return true;
        } catch (RuntimeException | LinkageError | StackOverflowError e) {
            if (failures[i]++ == 0) {
                console.accept("robot " + robots[i].id() + ": " + what + " failed at " + robots[i].getTime()
                        + " ms, keeping its last command: " + e);
            }
            return false;
        }
    }
}
