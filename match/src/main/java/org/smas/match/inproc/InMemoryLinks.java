package org.smas.match.inproc;

import java.net.InetSocketAddress;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import org.smas.protocol.CoachInstruction;
import org.smas.protocol.InstructionCopy;
import org.smas.protocol.Message;
import org.smas.protocol.ProtocolCodec;
import org.smas.protocol.ProtocolException;
import org.smas.protocol.RobotAction;
import org.smas.protocol.VisionFrame;
import org.smas.rcs.RobotDecider;
import org.smas.sim.net.ActionIntake;
import org.smas.sim.net.FramePublisher;
import org.smas.transport.MessageHandler;

/**
 * The wires of an in-process match, in place of the vision system's UDP frames, the coach's TCP instructions
 * and the robots' UDP actions. Every message is encoded to its protocol text and decoded again by each
 * receiver, as on the network, so a codec bug shows here too; delivery is synchronous on the match thread:
 * a frame reaches the coach, the coach's answer and the frame reach every robot, and every robot's action
 * reaches the simulator's {@link ActionIntake} before {@link #publish} returns. So the lockstep simulator
 * never waits, and the match is the one the seven processes play.
 *
 * <p>Under injected faults ({@link LinkFaults}) each delivery arrives zero, one or two times: each frame to
 * each receiver (the coach first, then the robots), each instruction to each robot, each action.
 */
final class InMemoryLinks implements FramePublisher {
    /** The coach's side: its answer to a frame, or null (a {@code FrameDecider}). */
    @FunctionalInterface
    interface Coach {
        CoachInstruction answer(VisionFrame frame);
    }

    /** Names the coach's socket for the simulator. */
    private static final InetSocketAddress COACH = InetSocketAddress.createUnresolved("coach", 1);

    private final ProtocolCodec codec = new ProtocolCodec();
    private final Coach coach;
    private final List<RobotDecider> robots = new ArrayList<>();
    private final Set<Integer> subscribed = new LinkedHashSet<>();
    private ActionIntake simulator;
    /** Where the coach's instruction copies go (the simulator's {@code InstructionIntake}). */
    private MessageHandler copies = (m, from) -> { };
    private LinkFaults faults = LinkFaults.none();
    private long messages;
    private long instructionsSent;

    InMemoryLinks(Coach coach) {
        this.coach = coach;
    }

    /** Where robots' actions go. */
    void connectSimulator(ActionIntake intake) {
        this.simulator = intake;
    }

    /** Where the coach's copies of its instructions go, as the coach process sends them to the action port. */
    void copyInstructionsTo(MessageHandler simulatorCopies) {
        this.copies = simulatorCopies;
    }

    /** Deliveries lose and duplicate as {@code f} decides from now on. */
    void injectFaults(LinkFaults f) {
        this.faults = f;
    }

    /** A robot that has its permit and subscribed to vision. */
    void addRobot(RobotDecider robot) {
        robots.add(robot);
        subscribed.add(robot.robotId());
    }

    /** Each robot sends its actions here (its {@link RobotDecider.ActionSink}); {@code from} names its socket. */
    RobotDecider.ActionSink actionsFrom(InetSocketAddress from) {
        return action -> {
            Message m = carry(action);
            for (int n = faults.actionCopies(); n > 0 && simulator != null; n--) {
                simulator.onMessage(m, from);
            }
        };
    }

    @Override
    public void publish(VisionFrame frame) {
        // one datagram, read once: the decoded records are immutable, so every receiver can share them
        VisionFrame received = (VisionFrame) carry(frame);
        CoachInstruction answer = null;
        for (int n = faults.frameCopies(); n > 0; n--) {
            CoachInstruction a = coach.answer(received); // a duplicate gets none: the coach drops it as reordered
            answer = answer == null ? a : answer;
        }
        CoachInstruction heard = answer == null ? null : (CoachInstruction) carry(answer);
        if (answer != null && answer.frameTag() >= 0) {
            copies.onMessage(carry(new InstructionCopy(answer)), COACH);
        }
        for (RobotDecider r : robots) {
            for (int n = faults.frameCopies(); n > 0; n--) {
                r.onFrame(received, false);
            }
            if (heard != null) {
                for (int n = faults.instructionCopies(); n > 0; n--) {
                    r.onInstruction(heard);
                }
                instructionsSent++; // sent, as the coach counts it, whether or not the network delivers it
            }
        }
    }

    @Override
    public Set<Integer> subscribedRobots() {
        return Set.copyOf(subscribed);
    }

    /** Messages carried (frames once, instructions and actions per robot). */
    long messages() {
        return messages;
    }

    /** Instructions delivered, one per robot per answer (the coach's count of sent instructions). */
    long instructionsSent() {
        return instructionsSent;
    }

    /** The message as its receiver reads it: encoded to protocol bytes and decoded again. */
    private Message carry(Message m) {
        messages++;
        byte[] bytes = codec.encodeBytes(m);
        try {
            return codec.decode(bytes, 0, bytes.length);
        } catch (ProtocolException e) {
            // what we encoded must decode: a codec bug, which must stop the match, not be played around
            throw new IllegalStateException("the protocol codec cannot read its own message: "
                    + new String(bytes, java.nio.charset.StandardCharsets.US_ASCII), e);
        }
    }
}
