package org.smas.rcs;

import java.util.function.IntFunction;
import org.smas.protocol.ObjectIds;
import org.smas.protocol.VisionFrame;
import org.smas.rcs.behaviour.Command;
import org.smas.rcs.hosted.HostedRobots;

/**
 * The robot of an RCS played by a team written outside SMAS ({@code smas rcs --brain teambots:CLASS}): the permit's
 * robot is hosted here, alone in its JVM, and steps once per frame of the running game, as the simulator steps a
 * hosted side once per tick. It follows no coach: a frame is decided at once, instructions are not read.
 * Frames of a waiting or paused game are not stepped (the simulator does not step its hosted teams then either).
 */
final class HostedPlayer {
    private final IntFunction<HostedRobots> host;
    private HostedRobots robots;
    private int robotId;
    private Command last;
    /** Whether the robot has shown a label: from then on every action says which (none included). */
    private boolean labelled;
    private boolean finished;

    /** @param host hosts the team's robot with the given id (its side follows from the id) */
    HostedPlayer(IntFunction<HostedRobots> host) {
        this.host = host;
    }

    /** The permit's robot: hosted afresh unless it is the one already played. */
    void onPermit(int id) {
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

    /** The robot played, or 0 before the first permit. */
    int robotId() {
        return robotId;
    }

    /** One step on a frame of the running game; a step that threw keeps the previous command. */
    Command step(VisionFrame frame) {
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
    String displayString() {
        String s = robots.displayString(robotId);
        s = s == null ? "" : s;
        labelled |= !s.isEmpty();
        return labelled ? s : null;
    }

    /** The command last sent. */
    Command last() {
        return last;
    }

    /** The final whistle: the team's end-of-trial calls, once. */
    void finish() {
        if (robots != null && !finished) {
            finished = true;
            robots.finish();
        }
    }
}
