package org.smas.rcs;

import java.util.function.IntFunction;
import java.util.function.LongSupplier;
import org.smas.protocol.CoachInstruction;
import org.smas.protocol.CoordinationMode;
import org.smas.protocol.GameState;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.VisionFrame;
import org.smas.rcs.behaviour.Command;
import org.smas.rcs.hosted.HostedRobots;

/**
 * The robot of an RCS played by a team written outside SMAS ({@code smas rcs --brain teambots:CLASS}): the permit's
 * robot is hosted here, alone in its JVM, and steps once per frame of the running game, as the simulator steps a
 * hosted side once per tick. It follows no coach: a frame is decided at once, instructions are not read.
 * Frames of a waiting or paused game are not stepped (the simulator does not step its hosted teams then either), but
 * they are answered, standing: a real-time simulator kicks off once every robot has answered a second of waiting
 * frames, and waits five seconds for one that does not.
 */
final class HostedPlayer implements RobotPlayer {
    private final IntFunction<HostedRobots> host;
    private final ActionSender out;
    private final DecisionStats stats;
    private final LongSupplier nanoClock;
    private HostedRobots robots;
    private int robotId;
    private Command last;
    /** Whether the robot has shown a label: from then on every action says which (none included). */
    private boolean labelled;
    private boolean finished;

    /**
     * @param host      hosts the team's robot with the given id (its side follows from the id)
     * @param nanoClock monotonic clock for the decision time
     */
    HostedPlayer(IntFunction<HostedRobots> host, ActionSender out, DecisionStats stats, LongSupplier nanoClock) {
        this.host = host;
        this.out = out;
        this.stats = stats;
        this.nanoClock = nanoClock;
    }

    /** The permit's robot: hosted afresh unless it is the one already played (the mode is the coach's business). */
    @Override
    public void onPermit(int id, CoordinationMode mode) {
        if (id == robotId) {
            return;
        }
        finish();
        robots = host.apply(id);
        robotId = id;
        finished = false;
        labelled = false;
        // what the simulator holds for a remote robot until its first command: standing, facing the other goal
        last = Command.stop(ObjectIds.sideOf(id).attackSign() > 0 ? 0 : Math.PI);
    }

    /**
     * Steps on the running game's frames; at the end it sends its last command and finishes. A frame of a game that is
     * not running is answered with the robot standing where it faces, unstepped.
     */
    @Override
    public void onFrame(VisionFrame frame, boolean newerQueued) {
        if (robotId == 0) {
            stats.frameSkipped();
            return;
        }
        if (frame.state() != GameState.RUNNING && frame.state() != GameState.ENDED) {
            out.send(frame, robotId, Command.stop(last.heading()), 0, 0, displayString());
            return;
        }
        if (frame.state() == GameState.ENDED) {
            out.send(frame, robotId, last, 0, 0, displayString());
            finish();
            out.gameEnded(robotId);
            return;
        }
        if (newerQueued) {
            stats.frameSkipped();
            return;
        }
        long t0 = nanoClock.getAsLong();
        Command c = step(frame);
        out.send(frame, robotId, c, (nanoClock.getAsLong() - t0) / 1000, 0, displayString());
    }

    /** A hosted team follows no coach. */
    @Override
    public void onInstruction(CoachInstruction instruction) {
    }

    @Override
    public int robotId() {
        return robotId;
    }

    /** One step on a frame of the running game; a step that threw keeps the previous command. */
    private Command step(VisionFrame frame) {
        Command c = robots.decide(robotId, frame);
        if (c != null) {
            last = c;
        }
        return last;
    }

    /**
     * The label to send with the robot's action: the one it shows after its last step, {@code ""} for none, or
     * {@code null} while it never showed one (its actions then carry no label, as those of our own brains). Sent
     * with every action rather than on changes, so a lost datagram delays a label by one frame at most.
     */
    private String displayString() {
        String s = robots.displayString(robotId);
        s = s == null ? "" : s;
        labelled |= !s.isEmpty();
        return labelled ? s : null;
    }

    /** The final whistle: the team's end-of-trial calls, once. */
    private void finish() {
        if (robots != null && !finished) {
            finished = true;
            robots.finish();
        }
    }
}
